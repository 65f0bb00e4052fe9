#include "kdtrace/accelerator.h"

#include <cstdio>
#include <stdexcept>

#include "geometry/embree_accelerator.h"
#include "kdtree/kdtree.h"

namespace kdtrace {

void Accelerator::intersectAll(std::span<const kdt::RayQuery> queries,
                               std::span<kdt::Hit> hits) const {
  if (queries.size() != hits.size()) throw std::invalid_argument("intersectAll: sizes differ");
  for (std::size_t i = 0; i < queries.size(); ++i)
    hits[i] = intersect(queries[i].ray, queries[i].tMin, queries[i].tMax);
}

void Accelerator::occludedAll(std::span<const kdt::RayQuery> queries,
                              std::span<std::uint8_t> occluded) const {
  if (queries.size() != occluded.size()) throw std::invalid_argument("occludedAll: sizes differ");
  for (std::size_t i = 0; i < queries.size(); ++i)
    occluded[i] = this->occluded(queries[i].ray, queries[i].tMin, queries[i].tMax);
}

namespace {

/// Tests every triangle: the reference the kd-tree is checked against. Like the tree it skips
/// degenerate triangles (kdt::isDegenerate), which Möller–Trumbore would otherwise hit when their
/// determinant rounds away from zero.
class BruteForce final : public Accelerator {
 public:
  BruteForce(std::vector<kdt::Triangle> triangles, kdt::TriangleTest test)
      : triangles_(std::move(triangles)), test_(test) {
    usable_.reserve(triangles_.size());
    for (const kdt::Triangle& t : triangles_) usable_.push_back(!kdt::isDegenerate(t));
  }

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override {
    kdt::Hit hit;
    const kdt::WatertightRay wr(ray);
    // The kd-tree's order of closest hits (at equal t the least id, not the last one tested), so
    // that the two agree on coplanar overlapping faces too.
    for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
      float t, u, v;
      if (!usable_[i] || !test(ray, wr, triangles_[i], tMin, tMax, t, u, v)) continue;
      if (!kdt::hitPrecedes(t, i, hit.t, hit.prim)) continue;
      tMax = t;
      hit = {t, u, v, i};
    }
    return hit;
  }

  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override {
    const kdt::WatertightRay wr(ray);
    float t, u, v;
    for (std::uint32_t i = 0; i < triangles_.size(); ++i)
      if (usable_[i] && test(ray, wr, triangles_[i], tMin, tMax, t, u, v)) return true;
    return false;
  }

  std::string name() const override { return "brute-force"; }
  double buildSeconds() const override { return 0.0; }
  std::vector<std::pair<std::string, std::string>> statistics() const override {
    return {{"triangles", std::to_string(triangles_.size())}};
  }

 private:
  bool test(const kdt::Ray& ray, const kdt::WatertightRay& wr, const kdt::Triangle& tri, float tMin,
            float tMax, float& t, float& u, float& v) const {
    return test_ == kdt::TriangleTest::Watertight
               ? kdt::intersectWatertight(wr, tri, tMin, tMax, t, u, v)
               : kdt::intersectMollerTrumbore(ray, tri, tMin, tMax, t, u, v);
  }

  std::vector<kdt::Triangle> triangles_;
  std::vector<char> usable_;
  kdt::TriangleTest test_;
};

class KdTreeAccelerator final : public Accelerator {
 public:
  KdTreeAccelerator(std::vector<kdt::Triangle> triangles, const kdt::Config& config)
      : tree_(std::move(triangles), config) {}

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const override {
    return tree_.intersect(ray, tMin, tMax);
  }
  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const override {
    return tree_.occluded(ray, tMin, tMax);
  }
  void intersectAll(std::span<const kdt::RayQuery> queries,
                    std::span<kdt::Hit> hits) const override {
    tree_.intersect(queries, hits);
  }
  void occludedAll(std::span<const kdt::RayQuery> queries,
                   std::span<std::uint8_t> occluded) const override {
    tree_.occluded(queries, occluded);
  }
  std::string name() const override { return "kd-tree"; }
  double buildSeconds() const override { return tree_.stats().buildSeconds; }
  std::vector<std::pair<std::string, std::string>> statistics() const override;

 private:
  kdt::KdTree tree_;
};

std::string fixed(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  return buf;
}

std::vector<std::pair<std::string, std::string>> KdTreeAccelerator::statistics() const {
  const kdt::Stats& s = tree_.stats();
  return {{"triangles", std::to_string(s.triangles)},
          {"nodes", std::to_string(s.nodes)},
          {"leaves", std::to_string(s.leaves)},
          {"empty leaves", std::to_string(s.emptyLeaves)},
          {"folded into parents", std::to_string(s.foldedEmptyLeaves)},
          {"max leaf depth", std::to_string(s.maxDepth)},
          {"mean leaf depth", fixed(s.meanLeafDepth, 2)},
          {"triangles per leaf", fixed(s.meanTrianglesPerLeaf, 2)},
          {"index entries", std::to_string(s.indices)},
          {"SAH cost", fixed(s.sahCost, 2)},
          {"memory (MiB)", fixed(double(s.bytes) / (1 << 20), 2)},
          {"peak build memory (MiB)", fixed(double(s.peakBuildBytes) / (1 << 20), 2)},
          {"build time (s)", fixed(s.buildSeconds, 3)}};
}

}  // namespace

bool acceleratorAvailable(AcceleratorKind kind) {
  return kind != AcceleratorKind::Embree || embreeAvailable();
}

std::unique_ptr<Accelerator> makeAccelerator(std::vector<kdt::Triangle> triangles,
                                             const AcceleratorOptions& options) {
  if (options.build) {
    std::unique_ptr<Accelerator> custom = options.build(std::move(triangles));
    if (!custom) throw std::invalid_argument("AcceleratorOptions::build returned no accelerator");
    return custom;
  }
  // Embree has its own (robust) triangle test; --triangle-test applies to ours.
  if (options.kind == AcceleratorKind::Embree)
    return makeEmbreeAccelerator(triangles, options.threads);
  if (options.kind == AcceleratorKind::BruteForce)
    return std::make_unique<BruteForce>(std::move(triangles), options.triangleTest);
  kdt::Config config;
  config.triangleTest = options.triangleTest;
  config.threads = options.threads;
  return std::make_unique<KdTreeAccelerator>(std::move(triangles), config);
}

}  // namespace kdtrace
