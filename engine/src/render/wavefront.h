// The Whitted model of render/whitted.h traced breadth first: a batch of primary rays generation
// by generation, each generation's closest hits in one Accelerator::intersectAll call, its shadow
// rays in one intersectAll (point lights) and one occludedAll (directional lights), its
// reflection and refraction rays forming the next generation. Many rays per call let the kd-tree
// interleave incoherent rays and trace coherent fours as packets (docs/kdtree.md, "Many rays at
// once"), which one-ray calls from a depth-first recursion cannot. Each generation after the first
// goes out grouped by direction octant (render/ray_order.h), so that its coherent fours are
// together.
//
// The radiance of every ray is the same float as WhittedIntegrator::trace gives it: every term
// comes from render/shading.h, and the sums are formed in the recursion's order. Each hit keeps a
// node with its local term, its unblocked light terms summed in light order, and its children's
// weights and result slots; after the last generation the nodes are evaluated in reverse creation
// order (a child's node is always created after its parent's), so each node reads finished
// children, and computes local + lights + w0·child0 + w1·child1 as shade() does.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "kdtree/geometry.h"
#include "render/shading.h"

namespace kdtrace {

/// The buffers of one thread's batches. Kept between batches (cleared, not freed), so that a
/// render allocates only while the first batches grow them: the memory is bounded by the largest
/// batch's rays, not the image's.
struct WavefrontBuffers {
  /// A ray of the generation being traced: where its radiance goes and its weight in its pixel.
  struct Link {
    std::uint32_t slot = 0;  ///< index into `radiance`
    PathWeight path;
  };
  /// A hit, waiting for its shadow answers and its children's radiance.
  struct Node {
    glm::vec3 local{0.0f};
    glm::vec3 lights{
        0.0f};  ///< the light terms times their shadow rays' transmittance, in light order
    glm::vec3 weight[2]{glm::vec3(0.0f), glm::vec3(0.0f)};
    std::uint32_t child[2]{0, 0};  ///< the children's slots in `radiance`
    std::uint32_t slot = 0;        ///< the slot of the ray that made this hit
    std::uint32_t children = 0;
  };
  /// A light term waiting for its shadow ray's answer.
  struct Shadow {
    std::uint32_t node = 0;
    std::uint32_t light = 0;  ///< index into Scene::lights
    glm::vec3 term{0.0f};
    ShadowQuery query;
  };

  /// The generation being traced, and the next one in hit order (orderByOctant moves it over).
  std::vector<kdt::RayQuery> queries, nextQueries;
  std::vector<Link> links, nextLinks;
  std::vector<kdt::Hit> hits;
  std::vector<glm::vec3> radiance;  ///< per ray of the batch, every generation
  std::vector<Node> nodes;
  std::vector<Shadow> shadows;
  /// Point-light queries first, then directional ones, each light's together (shadowBuckets).
  std::vector<kdt::RayQuery> shadowQueries;
  std::vector<std::uint32_t> shadowBuckets;
  std::vector<std::uint32_t> shadowOf;  ///< the `shadows` entry of each shadowQueries entry
  std::vector<kdt::Hit> shadowHits;
  std::vector<std::uint8_t> occluded;
  std::vector<glm::vec3> through;  ///< per `shadows` entry: shadowTransmittance
};

class WavefrontIntegrator {
 public:
  /// Keeps references; both must outlive the integrator. maxDepth 0 traces primary rays only.
  WavefrontIntegrator(const Scene& scene, const SceneGeometry& geometry, int maxDepth,
                      RaySkipping skipping = {});

  /// radiance[i] = WhittedIntegrator::trace(primary[i], 0, ...), bit for bit, with the same
  /// counts (the caller counts the primary rays). Rays are traced in the order given: consecutive
  /// coherent fours (a pixel's samples, neighbouring pixels) form packets.
  void trace(std::span<const kdt::Ray> primary, std::span<glm::vec3> radiance, RayCounts& counts,
             WavefrontBuffers& buffers) const;

 private:
  void shadeGeneration(int depth, RayCounts& counts, WavefrontBuffers& b) const;
  void shadeHit(const kdt::Hit& hit, std::size_t ray, int depth, RayCounts& counts,
                WavefrontBuffers& b) const;
  void resolveShadows(WavefrontBuffers& b) const;
  void evaluateNodes(WavefrontBuffers& b) const;

  const Scene& scene_;
  const SceneGeometry& geometry_;
  int maxDepth_;
  RaySkipping skipping_;
  bool passThrough_;  ///< shadowsPassThrough(scene_)
};

}  // namespace kdtrace
