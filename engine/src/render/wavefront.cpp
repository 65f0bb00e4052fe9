#include "render/wavefront.h"

#include <limits>
#include <stdexcept>

#include "render/ray_order.h"

namespace kdtrace {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

glm::vec3 toGlm(kdt::Vec3 v) {
  return {v.x, v.y, v.z};
}

}  // namespace

WavefrontIntegrator::WavefrontIntegrator(const Scene& scene, const SceneGeometry& geometry,
                                         int maxDepth, RaySkipping skipping)
    : scene_(scene),
      geometry_(geometry),
      maxDepth_(maxDepth),
      skipping_(skipping),
      passThrough_(shadowsPassThrough(scene)) {}

void WavefrontIntegrator::trace(std::span<const kdt::Ray> primary, std::span<glm::vec3> radiance,
                                RayCounts& counts, WavefrontBuffers& b) const {
  if (primary.size() != radiance.size())
    throw std::invalid_argument("WavefrontIntegrator::trace: sizes differ");
  b.queries.clear();
  b.links.clear();
  b.nodes.clear();
  b.radiance.assign(primary.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < primary.size(); ++i) {
    b.queries.push_back({primary[i], 0.0f, kInf});
    b.links.push_back({std::uint32_t(i), PathWeight{}});
  }
  for (int depth = 0; !b.queries.empty(); ++depth) {
    b.hits.resize(b.queries.size());
    geometry_.accelerator().intersectAll(b.queries, b.hits);
    shadeGeneration(depth, counts, b);
    resolveShadows(b);
    orderByOctant(b.nextQueries, b.nextLinks, b.queries, b.links);
  }
  evaluateNodes(b);
  for (std::size_t i = 0; i < primary.size(); ++i) radiance[i] = b.radiance[i];
}

void WavefrontIntegrator::shadeGeneration(int depth, RayCounts& counts, WavefrontBuffers& b) const {
  b.nextQueries.clear();
  b.nextLinks.clear();
  b.shadows.clear();
  for (std::size_t i = 0; i < b.queries.size(); ++i) {
    if (!b.hits[i].valid()) {
      b.radiance[b.links[i].slot] = missRadiance(scene_, toGlm(b.queries[i].ray.dir));
      continue;
    }
    shadeHit(b.hits[i], i, depth, counts, b);
  }
}

void WavefrontIntegrator::shadeHit(const kdt::Hit& hit, std::size_t ray, int depth,
                                   RayCounts& counts, WavefrontBuffers& b) const {
  const SurfaceHit surface = geometry_.surface(hit);
  const HitShading s = beginShading(scene_, surface, toGlm(b.queries[ray].ray.dir));
  const auto node = std::uint32_t(b.nodes.size());
  WavefrontBuffers::Node& n = b.nodes.emplace_back();
  n.local = s.local;
  n.slot = b.links[ray].slot;
  for (std::size_t l = 0; l < scene_.lights.size(); ++l) {
    WavefrontBuffers::Shadow shadow;
    shadow.node = node;
    shadow.light = std::uint32_t(l);
    if (lightTerm<ShadowBound::Later>(geometry_, s, scene_.lights[l], skipping_, shadow.term,
                                      shadow.query, counts))
      b.shadows.push_back(shadow);
  }
  if (depth >= maxDepth_) return;
  SecondaryRay rays[2];
  const int count = secondaryRays(geometry_, s, b.links[ray].path, skipping_, rays, counts);
  for (int k = 0; k < count; ++k) {
    const auto slot = std::uint32_t(b.radiance.size());
    b.radiance.emplace_back(0.0f);
    n.child[k] = slot;
    n.weight[k] = rays[k].weight;
    b.nextQueries.push_back({rays[k].ray, rays[k].tMin, kInf});
    b.nextLinks.push_back({slot, rays[k].path});
  }
  n.children = std::uint32_t(count);
}

void WavefrontIntegrator::resolveShadows(WavefrontBuffers& b) const {
  // Closest-hit queries (point lights: a blocker must lie before the segment's end) and any-hit
  // queries (directional lights) go in separate calls. Within each, a counting sort puts each
  // light's queries together in generation order: rays from neighbouring hits to one light are
  // coherent, so that fours of them form packets, where alternating lights would not.
  const std::size_t lights = scene_.lights.size();
  const auto bucket = [&](const WavefrontBuffers::Shadow& sh) {
    return (sh.query.toPoint ? 0 : lights) + sh.light;
  };
  b.shadowBuckets.assign(2 * lights + 1, 0);
  for (const WavefrontBuffers::Shadow& sh : b.shadows) ++b.shadowBuckets[bucket(sh) + 1];
  for (std::size_t k = 1; k < b.shadowBuckets.size(); ++k)
    b.shadowBuckets[k] += b.shadowBuckets[k - 1];
  const std::size_t points = b.shadowBuckets[lights];
  b.shadowQueries.resize(b.shadows.size());
  b.shadowOf.resize(b.shadows.size());
  for (std::size_t i = 0; i < b.shadows.size(); ++i) {
    const ShadowQuery& q = b.shadows[i].query;
    const std::uint32_t at = b.shadowBuckets[bucket(b.shadows[i])]++;
    b.shadowQueries[at] = {q.ray, q.tMin, q.tMax};
    b.shadowOf[at] = std::uint32_t(i);
  }
  const std::span<const kdt::RayQuery> all(b.shadowQueries);
  b.shadowHits.resize(points);
  b.occluded.resize(all.size() - points);
  geometry_.accelerator().intersectAll(all.first(points), b.shadowHits);
  geometry_.accelerator().occludedAll(all.subspan(points), b.occluded);
  b.through.assign(b.shadows.size(), glm::vec3(0.0f));
  for (std::size_t k = 0; k < points; ++k)
    b.through[b.shadowOf[k]] = shadowTransmittance(geometry_, b.shadows[b.shadowOf[k]].query,
                                                   b.shadowHits[k], passThrough_);
  for (std::size_t k = points; k < all.size(); ++k)
    b.through[b.shadowOf[k]] = shadowTransmittanceOccluded(
        geometry_, b.shadows[b.shadowOf[k]].query, b.occluded[k - points] != 0, passThrough_);
  // A node's entries are consecutive and in light order, as the recursion adds them; the terms
  // are weighted exactly as WhittedIntegrator::directLight weights them.
  for (std::size_t i = 0; i < b.shadows.size(); ++i)
    if (b.through[i] != glm::vec3(0.0f))
      b.nodes[b.shadows[i].node].lights += b.shadows[i].term * b.through[i];
}

void WavefrontIntegrator::evaluateNodes(WavefrontBuffers& b) const {
  for (std::size_t i = b.nodes.size(); i-- > 0;) {
    const WavefrontBuffers::Node& n = b.nodes[i];
    glm::vec3 colour = n.local + n.lights;
    for (std::uint32_t k = 0; k < n.children; ++k) colour += n.weight[k] * b.radiance[n.child[k]];
    b.radiance[n.slot] = colour;
  }
}

}  // namespace kdtrace
