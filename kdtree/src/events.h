// Split-candidate events of Wald & Havran (2006), §4.2: a triangle whose (clipped) bounds span
// [lo, hi] on an axis contributes a start event at lo and an end event at hi, or one planar event
// where lo == hi. One list per axis, sorted once at the root by (position, type) with
// end < planar < start, and kept sorted as it is split down the tree.
#pragma once

#include <cstdint>
#include <vector>

#include "kdtree/geometry.h"

namespace kdt::detail {

enum class EventType : std::uint32_t { End = 0, Planar = 1, Start = 2 };

/// 8 bytes: the position and (triangle << 2 | type).
struct Event {
  float pos;
  std::uint32_t data;

  Event() = default;
  Event(float p, std::uint32_t tri, EventType type)
      : pos(p), data((tri << 2) | static_cast<std::uint32_t>(type)) {}
  EventType type() const { return static_cast<EventType>(data & 3u); }
  std::uint32_t tri() const { return data >> 2; }
};

/// Sweep order; the triangle breaks ties so that the order, and hence the tree, is unique.
inline bool operator<(const Event& a, const Event& b) {
  if (a.pos != b.pos) return a.pos < b.pos;
  if (a.type() != b.type()) return a.type() < b.type();
  return a.tri() < b.tri();
}

using EventList = std::vector<Event>;

/// Appends the events of a triangle with bounds `box` on `axis`.
inline void addEvents(EventList& list, std::uint32_t tri, const Aabb& box, int axis) {
  if (box.lo[axis] == box.hi[axis]) {
    list.emplace_back(box.lo[axis], tri, EventType::Planar);
  } else {
    list.emplace_back(box.lo[axis], tri, EventType::Start);
    list.emplace_back(box.hi[axis], tri, EventType::End);
  }
}

}  // namespace kdt::detail
