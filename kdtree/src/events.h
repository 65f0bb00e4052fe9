// Split-candidate events of Wald & Havran (2006), §4.2: a triangle whose (clipped) bounds span
// [lo, hi] on an axis contributes a start event at lo and an end event at hi, or one planar event
// where lo == hi. One list per axis, sorted once by (position, type) with end < planar < start,
// and kept sorted as it is split down the tree.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kdtree/geometry.h"

namespace kdt::detail {

enum class EventType : std::uint32_t { End = 0, Planar = 1, Start = 2 };

/// The bits of a float as an unsigned integer of the same order (sign flipped for positives, all
/// bits flipped for negatives). −0 is taken as +0 first, so that equal positions have equal keys.
inline std::uint32_t orderedBits(float f) {
  const auto u = std::bit_cast<std::uint32_t>(f + 0.0f);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

inline float fromOrderedBits(std::uint32_t k) {
  return std::bit_cast<float>((k & 0x80000000u) ? (k & 0x7FFFFFFFu) : ~k);
}

/// 8 bytes, one integer whose order is the sweep order (position, type, triangle): the ordered
/// position bits, then the type in 2 bits and the triangle in 30. The triangle breaks ties so that
/// the order, and hence the tree, is unique; comparing one integer makes sorting several times
/// cheaper than comparing the fields in turn.
struct Event {
  std::uint64_t key;

  Event() = default;
  Event(float p, std::uint32_t tri, EventType type)
      : key((std::uint64_t{orderedBits(p)} << 32) | (static_cast<std::uint64_t>(type) << 30) |
            tri) {}
  std::uint32_t posKey() const { return static_cast<std::uint32_t>(key >> 32); }
  float pos() const { return fromOrderedBits(posKey()); }
  EventType type() const { return static_cast<EventType>((key >> 30) & 3u); }
  std::uint32_t tri() const { return static_cast<std::uint32_t>(key) & 0x3FFFFFFFu; }
};

inline bool operator<(Event a, Event b) {
  return a.key < b.key;
}

using EventList = std::vector<Event>;

/// One axis's events of a node: a range of a larger list.
struct EventSpan {
  const Event* data;
  std::size_t size;
};

/// Writes the events of a triangle with bounds `box` on `axis` at `out`; returns how many (1, 2).
inline std::size_t writeEvents(Event* out, std::uint32_t tri, const Aabb& box, int axis) {
  if (box.lo[axis] == box.hi[axis]) {
    out[0] = Event(box.lo[axis], tri, EventType::Planar);
    return 1;
  }
  out[0] = Event(box.lo[axis], tri, EventType::Start);
  out[1] = Event(box.hi[axis], tri, EventType::End);
  return 2;
}

}  // namespace kdt::detail
