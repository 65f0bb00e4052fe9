// The two levels of an instanced scene (docs/instancing.md): the non-instanced triangles in one
// accelerator as a scene without instances has them, one accelerator per distinct instanced mesh
// range in object space, and a kdt::BoxTree over the instances' world boxes. A ray enters an
// instance transformed into its object space (direction not renormalised, so t stays in world
// units), where the bottom level's watertight test holds as it does for any ray.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "kdtrace/accelerator.h"
#include "kdtree/box_tree.h"

namespace kdtrace {

/// An affine map as three rows of four: x'_i = Σ_j m[i][j]·x_j + m[i][3].
struct Affine3x4 {
  float m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

  kdt::Vec3 point(kdt::Vec3 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
            m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
  }
  kdt::Vec3 vector(kdt::Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};

/// One instance as the top level sees it.
struct InstanceLevel {
  Affine3x4 worldToObject;
  std::uint32_t prototype = 0;  ///< which bottom-level accelerator
  std::uint32_t firstPrim = 0;  ///< Hit::prim of its triangle 0: ids run on instance after instance
};

class InstancedAccelerator final : public Accelerator {
 public:
  /// `flat` answers with ids from 0 (it may be null: no non-instanced triangles); instance i's
  /// triangle k is id instances[i].firstPrim + k, and its box in world space is worldBoxes[i].
  /// `bottomTriangles`: the prototypes' triangles together, for statistics().
  InstancedAccelerator(std::unique_ptr<Accelerator> flat,
                       std::vector<std::unique_ptr<Accelerator>> prototypes,
                       std::vector<InstanceLevel> instances, std::vector<kdt::Aabb> worldBoxes,
                       std::size_t bottomTriangles);

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override;
  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override;
  void intersectAll(std::span<const kdt::RayQuery> queries,
                    std::span<kdt::Hit> hits) const override;
  void occludedAll(std::span<const kdt::RayQuery> queries,
                   std::span<std::uint8_t> occluded) const override;
  std::string name() const override;
  double buildSeconds() const override { return buildSeconds_; }
  std::vector<std::pair<std::string, std::string>> statistics() const override;

  const std::vector<InstanceLevel>& instances() const { return instances_; }
  /// The instance whose id range holds `prim`, which must be an instanced triangle's id.
  std::uint32_t instanceOf(std::uint32_t prim) const;

 private:
  /// The closest instanced hit that precedes `best` (kdt::hitPrecedes), or `best`.
  kdt::Hit intersectInstances(const kdt::Ray& ray, float tMin, kdt::Hit best) const;
  bool occludedInstances(const kdt::Ray& ray, float tMin, float tMax) const;

  std::unique_ptr<Accelerator> flat_;
  std::vector<std::unique_ptr<Accelerator>> prototypes_;
  std::vector<InstanceLevel> instances_;
  kdt::BoxTree top_;
  double buildSeconds_ = 0.0;
  std::size_t bottomTriangles_ = 0;
};

}  // namespace kdtrace
