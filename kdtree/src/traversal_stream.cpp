// Many independent rays traced by one thread at once: the traversal of traversal.cpp, interleaved
// over kLanes rays, with an interior step that does not branch on the plane test.
//
// A single incoherent ray spends most of its time on mispredicted branches: which child comes
// first, whether each is visited, whether the node has one child or two
// (docs/kdtree-experiments.md, "Where the time goes"). Written without those branches, one ray's
// step waits for its whole chain of dependent work instead (the node's load, the plane distance,
// the comparisons, the choice of the next node), and single rays measured no faster. Several rays
// stepped in turn give the processor independent chains to overlap, as Aila & Laine's "persistent
// threads" do on a GPU ("Understanding the Efficiency of Ray Traversal on GPUs", HPG 2009) and as
// software pipelining does for pointer chasing. Each ray visits the same nodes in the same order
// and tests the same triangles against the same closest hit as in traversal.cpp, so the hits are
// the same bits. Runs of four coherent rays (a camera's, through neighbouring pixels) are traced as
// packets instead (traversal_packet.h), which share the walk.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "kdtree/kdtree.h"
#include "node.h"
#include "ray_clip.h"
#include "traversal_packet.h"
#include "watertight4.h"

namespace kdt {
namespace {

using detail::kStackSize;
using detail::kWiden;
/// Rays in flight per thread. Four already give the processor enough independent work (1, 2, 4, 8
/// and 16 traced random rays at 0.87, 1.25 and 1.36–1.38× the single-ray speed; docs/kdtree.md,
/// "Internal constants"); eight leave room for a core with a larger reorder window.
constexpr int kLanes = 8;

struct StackEntry {
  std::uint32_t node;
  float t0, t1;
};

/// The state of one ray in flight.
struct Lane {
  std::uint32_t index = 0;
  float t0 = 0, t1 = 0;
  int top = 0;
  float org[3], rcp[3];
  std::uint32_t belowFirst[3];  ///< all ones where the direction is positive on the axis
  float tMin = 0, best = 0;
  bool live = false;
  Hit hit;
  std::size_t query = 0;
  WatertightRay wr{Ray{}};
  StackEntry stack[kStackSize]{};  // zeros: any-hit steps read an entry above the top (masked)
};

inline std::uint32_t select(std::uint32_t mask, std::uint32_t a, std::uint32_t b) {
  return (a & mask) | (b & ~mask);
}
inline float select(std::uint32_t mask, float a, float b) {
  return std::bit_cast<float>(
      select(mask, std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b)));
}
inline std::uint32_t maskOf(bool b) {
  return 0u - static_cast<std::uint32_t>(b);
}

/// The answers: closest hits, or a byte per query for any-hit queries.
template <bool AnyHit>
using Answer = std::conditional_t<AnyHit, std::uint8_t, Hit>;

/// Packets: whether the stream looks for runs of four coherent rays (mostlyPackets).
template <bool AnyHit, bool Packets>
class Stream {
 public:
  Stream(const KdTree& tree, const detail::NodeArray& nodes, const detail::LeafTriangles& tris,
         std::span<const RayQuery> queries, std::span<Answer<AnyHit>> answers)
      : tree_(tree), nodes_(nodes), tris_(tris), queries_(queries), answers_(answers) {}

  void run() {
    int live = 0;
    for (Lane& l : lanes_) live += start(l);
    while (live > 0) {
      for (Lane& l : lanes_) {
        if (!l.live) continue;
        if (step(l)) continue;
        answer(l.query, l.hit);
        live -= 1 - start(l);
      }
    }
  }

 private:
  void answer(std::size_t q, const Hit& hit) {
    if constexpr (AnyHit)
      answers_[q] = hit.valid();
    else
      answers_[q] = hit;
  }

  /// The single-ray query, for the rays that need its special paths.
  void answerAlone(std::size_t q) {
    const RayQuery& query = queries_[q];
    if constexpr (AnyHit)
      answers_[q] = tree_.occluded(query.ray, query.tMin, query.tMax);
    else
      answers_[q] = tree_.intersect(query.ray, query.tMin, query.tMax);
  }

  /// Whether the four queries from `q` on form a packet (traversal_packet.h), which is then
  /// traced and answered. Out of line, and start() always inlined: with this inlined, GCC made
  /// start() a call from the lanes' loop, and random rays ran 5–10% slower.
  [[gnu::noinline]] bool answeredAsPacket(std::size_t q) {
    if (nodes_.empty() || !detail::formsPacket(&queries_[q], coherence_)) return false;
    Hit hits[4];
    detail::tracePacket<AnyHit>(nodes_, tris_, tree_.bounds(), &queries_[q], hits);
    for (int k = 0; k < 4; ++k) answer(q + k, hits[k]);
    return true;
  }

  /// Gives the lane the next query that needs traversal, answering the others on the way;
  /// whether one was left.
  [[gnu::always_inline]] bool start(Lane& l) {
    while (next_ < queries_.size()) {
      // Packets of four from every fourth query on: a camera's rays through neighbouring pixels
      // come in order. Where a stream looks for them at all (mostlyPackets), an incoherent run
      // costs one comparison: its first and last rays differ in sign seven times in eight.
      if (Packets && next_ % 4 == 0 && next_ + 4 <= queries_.size() &&
          detail::directionSigns(queries_[next_].ray.dir) ==
              detail::directionSigns(queries_[next_ + 3].ray.dir) &&
          answeredAsPacket(next_)) {
        next_ += 4;
        continue;
      }
      const std::size_t q = next_++;
      const RayQuery& query = queries_[q];
      const Ray& ray = query.ray;
      if (nodes_.empty() || detail::needsSingleRayPath(ray, query.tMin, query.tMax)) {
        answerAlone(q);
        continue;
      }
      const float dir[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
      const float org[3] = {ray.org.x, ray.org.y, ray.org.z};
      for (int a = 0; a < 3; ++a) {
        l.org[a] = org[a];
        l.rcp[a] = 1 / dir[a];
        l.belowFirst[a] = maskOf(dir[a] > 0);
      }
      float t0 = query.tMin, t1 = query.tMax;
      if (!detail::clipToBox(l.org, dir, l.rcp, tree_.bounds(), t0, t1)) {
        answer(q, Hit{});
        continue;
      }
      l.wr = WatertightRay(ray);
      l.tMin = query.tMin;
      l.best = query.tMax;
      l.hit = Hit{};
      l.index = 0;
      l.t0 = t0;
      l.t1 = t1;
      l.top = 0;
      l.query = q;
      l.live = true;
      return true;
    }
    l.live = false;
    return false;
  }

  /// Where a step goes: the children to visit (masks) and the parts of the interval on either
  /// side of the plane. A leaf visits neither, and so does a cell that starts beyond the closest
  /// hit: the check that traversal.cpp makes when it pops a cell is made when the cell is reached.
  struct Visit {
    std::uint32_t first = 0, second = 0, visitFirst = 0, visitSecond = 0;
    float tpLo = 0, tpHi = 0;
  };

  /// One interior step, or one leaf, and the move to the next cell; whether the ray goes on.
  bool step(Lane& l) {
    const detail::NodeView node{nodes_[l.index]};
    Visit v;
    if (!node.isLeaf())
      v = split(l, node);
    else if (leaf(l, node) && AnyHit)
      return false;
    return advance(l, v);
  }

  Visit split(const Lane& l, detail::NodeView node) const {
    const int axis = node.axis();
    const std::uint32_t payload = node.payload();
    const std::uint32_t below = l.index + 1;
    const std::uint32_t oneSided = maskOf(payload <= detail::kBelowIsEmpty);
    const std::uint32_t above = select(oneSided, below, payload);
    __builtin_prefetch(&nodes_[above]);
    Visit v;
    const float tp = (node.split() - l.org[axis]) * l.rcp[axis];
    const float err = std::fabs(tp) * kWiden;
    v.tpLo = tp - err;
    v.tpHi = tp + err;
    const std::uint32_t belowFirst = l.belowFirst[axis];
    v.first = select(belowFirst, below, above);
    v.second = select(belowFirst, above, below);
    // A one-sided node's payload names its empty side, kBelowIsEmpty (1) or kAboveIsEmpty (0),
    // and a two-sided node's payload is neither: the first child is missing where the payload
    // names the side the ray sees first.
    static_assert(detail::kBelowIsEmpty == 1 && detail::kAboveIsEmpty == 0);
    const std::uint32_t firstSide = belowFirst & 1u;
    v.visitFirst = maskOf(payload != firstSide) & maskOf(v.tpHi >= l.t0);
    v.visitSecond = maskOf(payload != (firstSide ^ 1u)) & maskOf(v.tpLo <= l.t1);
    return v;
  }

  /// Moves to the first child visited, or else pops the next cell, without a branch on which;
  /// whether there was a cell to go to.
  bool advance(Lane& l, const Visit& v) {
    // As in traversal.cpp: the second child's entry is live only if both are visited, and
    // narrowing by the plane is the identity where the other child lies outside the interval.
    l.stack[l.top] = {v.second, std::max(l.t0, v.tpLo), l.t1};
    if constexpr (!AnyHit) {
      l.top += static_cast<int>(v.visitFirst & v.visitSecond & 1u);
      if (!(v.visitFirst | v.visitSecond)) return pop(l);
      l.index = select(v.visitFirst, v.first, v.second);
      l.t1 = select(v.visitFirst, std::min(l.t1, v.tpHi), l.t1);
      l.t0 = select(v.visitFirst, l.t0, std::max(l.t0, v.tpLo));
      return true;
    }
    // Any hit: the next cell is the first child if it is visited, else the entry that is then on
    // the stack top: the second child's, just written, or the one pushed last.
    const int top =
        l.top + static_cast<int>(v.visitSecond & 1u) - static_cast<int>(~v.visitFirst & 1u);
    if (top < 0) return false;
    l.top = top;
    const StackEntry next = l.stack[top];
    l.index = select(v.visitFirst, v.first, next.node);
    l.t1 = select(v.visitFirst, std::min(l.t1, v.tpHi), next.t1);
    l.t0 = select(v.visitFirst, l.t0, next.t0);
    return true;
  }

  /// Tests the leaf's triangles; whether one was hit.
  [[gnu::flatten]] bool leaf(Lane& l, detail::NodeView node) {
    const std::uint64_t* entries = nodes_.data() + l.index;
    const std::uint32_t n = node.triangleCount();
    bool found = false;
    // The first four without a loop whose length is a coin toss (a short leaf requests its last
    // triangle again), the rest in a loop most leaves skip.
    for (std::uint32_t i = 0; i < 4; ++i)
      __builtin_prefetch(&tris_[detail::leafEntry(entries, std::min(i, n - 1))]);
    for (std::uint32_t i = 4; i < n; ++i) __builtin_prefetch(&tris_[detail::leafEntry(entries, i)]);
    for (std::uint32_t i = 0; i < n; i += 4) {
      const detail::Group group = detail::leafGroup(entries, tris_, i, n);
      const detail::LaneHit lane =
          detail::intersectWatertight4<AnyHit>(l.wr, group, l.tMin, l.best, l.hit.prim);
      if (lane.lane < 0) continue;
      l.hit = {lane.t, lane.u, lane.v, group.id[lane.lane]};
      l.best = lane.t;
      found = true;
      if constexpr (AnyHit) return true;
    }
    return found;
  }

  /// Moves to the next cell on the stack that may hold a closer hit; whether there was one.
  bool pop(Lane& l) {
    do {
      if (l.top == 0) return false;
      --l.top;
    } while (l.stack[l.top].t0 > l.best);
    l.index = l.stack[l.top].node;
    l.t0 = l.stack[l.top].t0;
    l.t1 = l.stack[l.top].t1;
    return true;
  }

  const KdTree& tree_;
  const detail::NodeArray& nodes_;
  const detail::LeafTriangles& tris_;
  std::span<const RayQuery> queries_;
  std::span<Answer<AnyHit>> answers_;
  std::size_t next_ = 0;
  const detail::PacketCoherence coherence_ = detail::packetCoherence(tree_.bounds());
  Lane lanes_[kLanes];
};

/// Whether most of the first 64 runs of four queries form packets: only then does the stream look
/// for them. The check on every fourth query, small as it is, cost incoherent streams 3–6%
/// (docs/kdtree-experiments.md, "Packets"); a mixed stream gets the answers right either way.
bool mostlyPackets(std::span<const RayQuery> queries, const Aabb& bounds) {
  const std::size_t runs = std::min<std::size_t>(64, queries.size() / 4);
  const detail::PacketCoherence coherence = detail::packetCoherence(bounds);
  std::size_t packets = 0;
  for (std::size_t i = 0; i < runs; ++i) packets += detail::formsPacket(&queries[4 * i], coherence);
  return runs > 0 && 2 * packets > runs;
}

template <bool AnyHit>
void runStream(const KdTree& tree, const detail::NodeArray& nodes,
               const detail::LeafTriangles& tris, std::span<const RayQuery> queries,
               std::span<Answer<AnyHit>> answers) {
  if (mostlyPackets(queries, tree.bounds()))
    Stream<AnyHit, true>(tree, nodes, tris, queries, answers).run();
  else
    Stream<AnyHit, false>(tree, nodes, tris, queries, answers).run();
}

void checkSizes(std::size_t queries, std::size_t answers) {
  if (queries != answers)
    throw std::invalid_argument("kd-tree stream query: " + std::to_string(queries) +
                                " rays but room for " + std::to_string(answers) + " answers");
}

}  // namespace

void KdTree::intersect(std::span<const RayQuery> queries, std::span<Hit> hits) const {
  checkSizes(queries.size(), hits.size());
  if (config_.triangleTest == TriangleTest::Watertight) {
    runStream<false>(*this, nodes_, triangles_, queries, hits);
    return;
  }
  for (std::size_t i = 0; i < queries.size(); ++i)
    hits[i] = intersect(queries[i].ray, queries[i].tMin, queries[i].tMax);
}

void KdTree::occluded(std::span<const RayQuery> queries, std::span<std::uint8_t> occluded) const {
  checkSizes(queries.size(), occluded.size());
  if (config_.triangleTest == TriangleTest::Watertight) {
    runStream<true>(*this, nodes_, triangles_, queries, occluded);
    return;
  }
  for (std::size_t i = 0; i < queries.size(); ++i)
    occluded[i] = this->occluded(queries[i].ray, queries[i].tMin, queries[i].tMax);
}

}  // namespace kdt
