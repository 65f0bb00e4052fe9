#include "geometry/instanced_accelerator.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace kdtrace {
namespace {

kdt::Ray toObject(const InstanceLevel& instance, const kdt::Ray& ray) {
  return {instance.worldToObject.point(ray.org), instance.worldToObject.vector(ray.dir)};
}

}  // namespace

InstancedAccelerator::InstancedAccelerator(std::unique_ptr<Accelerator> flat,
                                           std::vector<std::unique_ptr<Accelerator>> prototypes,
                                           std::vector<InstanceLevel> instances,
                                           std::vector<kdt::Aabb> worldBoxes,
                                           std::size_t bottomTriangles)
    : flat_(std::move(flat)),
      prototypes_(std::move(prototypes)),
      instances_(std::move(instances)),
      bottomTriangles_(bottomTriangles) {
  const auto start = std::chrono::steady_clock::now();
  top_ = kdt::BoxTree(std::move(worldBoxes));
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (flat_) buildSeconds_ += flat_->buildSeconds();
  for (const auto& p : prototypes_) buildSeconds_ += p->buildSeconds();
}

std::uint32_t InstancedAccelerator::instanceOf(std::uint32_t prim) const {
  const auto it = std::upper_bound(
      instances_.begin(), instances_.end(), prim,
      [](std::uint32_t p, const InstanceLevel& instance) { return p < instance.firstPrim; });
  if (it == instances_.begin()) throw std::out_of_range("instanceOf: not an instanced triangle");
  return std::uint32_t(it - instances_.begin()) - 1;
}

kdt::Hit InstancedAccelerator::intersectInstances(const kdt::Ray& ray, float tMin,
                                                  kdt::Hit best) const {
  top_.traverse(ray, tMin, best.t, [&](std::uint32_t id, float tMax) {
    const InstanceLevel& instance = instances_[id];
    const kdt::Hit h =
        prototypes_[instance.prototype]->intersect(toObject(instance, ray), tMin, tMax);
    // Ids grow with the instance, so the order of closest hits is the flattened scene's.
    if (h.valid() && kdt::hitPrecedes(h.t, instance.firstPrim + h.prim, best.t, best.prim))
      best = {h.t, h.u, h.v, instance.firstPrim + h.prim};
    return best.t;
  });
  return best;
}

bool InstancedAccelerator::occludedInstances(const kdt::Ray& ray, float tMin, float tMax) const {
  bool blocked = false;
  top_.traverse(ray, tMin, tMax, [&](std::uint32_t id, float t) {
    const InstanceLevel& instance = instances_[id];
    blocked = prototypes_[instance.prototype]->occluded(toObject(instance, ray), tMin, t);
    return blocked ? -std::numeric_limits<float>::infinity() : t;
  });
  return blocked;
}

kdt::Hit InstancedAccelerator::intersect(const kdt::Ray& ray, float tMin, float tMax) const {
  kdt::Hit best = flat_ ? flat_->intersect(ray, tMin, tMax) : kdt::Hit{};
  if (!best.valid()) best.t = tMax;
  best = intersectInstances(ray, tMin, best);
  if (!best.valid()) best.t = std::numeric_limits<float>::infinity();
  return best;
}

bool InstancedAccelerator::occluded(const kdt::Ray& ray, float tMin, float tMax) const {
  if (flat_ && flat_->occluded(ray, tMin, tMax)) return true;
  return occludedInstances(ray, tMin, tMax);
}

void InstancedAccelerator::intersectAll(std::span<const kdt::RayQuery> queries,
                                        std::span<kdt::Hit> hits) const {
  if (queries.size() != hits.size()) throw std::invalid_argument("intersectAll: sizes differ");
  // The flat part keeps its stream traversal; the instances are entered ray by ray.
  if (flat_) flat_->intersectAll(queries, hits);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    kdt::Hit best = flat_ ? hits[i] : kdt::Hit{};
    if (!best.valid()) best.t = queries[i].tMax;
    hits[i] = intersectInstances(queries[i].ray, queries[i].tMin, best);
    if (!hits[i].valid()) hits[i].t = std::numeric_limits<float>::infinity();
  }
}

void InstancedAccelerator::occludedAll(std::span<const kdt::RayQuery> queries,
                                       std::span<std::uint8_t> occluded) const {
  if (queries.size() != occluded.size()) throw std::invalid_argument("occludedAll: sizes differ");
  if (flat_) flat_->occludedAll(queries, occluded);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (flat_ && occluded[i]) continue;
    occluded[i] = occludedInstances(queries[i].ray, queries[i].tMin, queries[i].tMax);
  }
}

std::string InstancedAccelerator::name() const {
  const Accelerator* any = flat_                 ? flat_.get()
                           : prototypes_.empty() ? nullptr
                                                 : prototypes_[0].get();
  return (any ? any->name() : std::string("kd-tree")) + ", two levels";
}

std::vector<std::pair<std::string, std::string>> InstancedAccelerator::statistics() const {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f", buildSeconds_);
  std::vector<std::pair<std::string, std::string>> out = {
      {"instances", std::to_string(instances_.size())},
      {"instanced meshes (bottom-level trees)", std::to_string(prototypes_.size())},
      {"bottom-level triangles", std::to_string(bottomTriangles_)},
      {"top-level nodes", std::to_string(top_.nodeCount())},
      {"top-level leaf entries", std::to_string(top_.leafEntryCount())},
      {"top-level memory (bytes per instance)",
       std::to_string((top_.bytes() + instances_.size() * sizeof(InstanceLevel)) /
                      std::max<std::size_t>(1, instances_.size()))},
      {"build time (s)", seconds}};
  if (flat_)
    for (auto& [key, value] : flat_->statistics()) out.emplace_back("flat " + key, value);
  return out;
}

}  // namespace kdtrace
