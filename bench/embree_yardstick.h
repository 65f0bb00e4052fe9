// Embree 3 (Wald et al., "Embree: A Kernel Framework for Efficient CPU Ray Tracing", SIGGRAPH
// 2014) over the same triangles, as the benchmark's yardstick. Only embree_yardstick.cpp includes
// Embree; without KDTRACE_HAVE_EMBREE this header is not used.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kdtree/geometry.h"

namespace kdtrace::bench {

class EmbreeYardstick {
 public:
  /// Builds with RTC_SCENE_FLAG_ROBUST and RTC_BUILD_QUALITY_HIGH on `threads` build threads.
  EmbreeYardstick(const std::vector<kdt::Triangle>& triangles, int threads);
  ~EmbreeYardstick();
  EmbreeYardstick(const EmbreeYardstick&) = delete;
  EmbreeYardstick& operator=(const EmbreeYardstick&) = delete;

  kdt::Hit intersect(const kdt::Ray& ray, float tMin, float tMax) const;
  bool occluded(const kdt::Ray& ray, float tMin, float tMax) const;
  /// Embree's stream queries (rtcIntersect1M, rtcOccluded1M, incoherent context), a chunk of
  /// rays per call: the yardstick for the kd-tree's queries of many rays at once.
  void intersect(std::span<const kdt::RayQuery> queries, std::span<kdt::Hit> hits) const;
  void occluded(std::span<const kdt::RayQuery> queries, std::span<std::uint8_t> occluded) const;
  double buildSeconds() const { return buildSeconds_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double buildSeconds_ = 0.0;
};

}  // namespace kdtrace::bench
