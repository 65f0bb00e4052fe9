// Wald & Havran's sweep build over one subtree. The subtree's triangles are numbered 0..n−1 (in
// the order of their ids, so the event order, which breaks ties by triangle, is the same as with
// the ids) and copied, so that the classification flags and the triangles that straddlers are
// clipped from are small arrays that stay in cache. The event lists of the nodes on the current
// path live in one per-thread stack (Arena): a split pushes its children's lists and pops them
// when both are built, so the build allocates nothing per node.
#include "sweep_build.h"

#include <algorithm>

#include "clip.h"
#include "event_sort.h"
#include "events.h"
#include "sah_sweep.h"
#include "scratch_stack.h"

namespace kdt::detail {
namespace {

enum Side : std::uint8_t { kBoth = 0, kLeft = 1, kRight = 2 };

/// The subtree's triangles: the caller's index of each, and a copy of it.
struct LocalTriangles {
  std::vector<std::uint32_t> id;
  std::vector<Triangle> tris;
};

/// A node's event lists, as ranges of its thread's Arena.
struct SweepNode {
  std::size_t begin[3] = {0, 0, 0};
  std::size_t size[3] = {0, 0, 0};
  Aabb box;
  std::size_t count = 0;  ///< triangles, i.e. start and planar events on any one axis
};

/// The event lists pushed per triangle at a sweep root: its own (up to 6), and at each split on the
/// path room for both children's lists as long as the node's own (12 per triangle of the node,
/// plus the straddlers' copies), so about 6 + 12·(1 + 1/2 + 1/4 …) in all; the stack grows where
/// this is not enough. At 24 it grew (a copy of what it held) at nearly every sweep root of the
/// 1M grid, 33,387 times copying 296 MB; at 48, 24 times copying 0.5 MB (docs/kdtree.md).
constexpr std::size_t kEventRoomPerTriangle = 48;

/// One job's working memory: the stack of event lists, the classification flags (all kBoth
/// between splits) and the scratch lists of a split.
class Arena {
 public:
  Arena(std::size_t triangles, std::size_t events, MemoryTracker& memory)
      : events(events, memory), flags(triangles, kBoth), memory_(memory) {
    memory_.add(flags.size());
  }
  ~Arena() { memory_.remove(flags.size()); }
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  std::size_t push(std::size_t n) { return events.push(n); }
  /// sortEvents with this arena's scratch room.
  void sort(Event* list, std::size_t n) {
    if (sortScratch.size() < sortScratchSize(n)) sortScratch.resize(sortScratchSize(n));
    sortEvents(list, n, sortScratch.data());
  }

  ScratchStack<Event> events;
  std::vector<std::uint8_t> flags;
  std::vector<std::uint32_t> straddlers;
  EventList fresh[2][3];  ///< the clipped straddlers' events, per child and axis
  EventList sortScratch;  ///< sortEvents' room

 private:
  MemoryTracker& memory_;
};

class SweepBuilder {
 public:
  SweepBuilder(const BuildContext& ctx, const LocalTriangles& local) : ctx_(ctx), local_(local) {}

  void build(Arena& arena, const SweepNode& node, int depth, Subtree& out) const;

 private:
  void leaf(const Arena& arena, const SweepNode& node, Subtree& out) const;
  void split(Arena& arena, const SweepNode& node, const SplitChoice& s,
             SweepNode (&child)[2]) const;
  void classify(Arena& arena, const SweepNode& node, const SplitChoice& s, SweepNode& left,
                SweepNode& right) const;
  void clipStraddlers(Arena& arena, const SweepNode& node, const SplitChoice& s,
                      SweepNode (&child)[2]) const;
  void distribute(Arena& arena, const SweepNode& node, SweepNode (&child)[2]) const;
  void cutEmpty(Arena& arena, const SweepNode& node, const SplitChoice& s, int depth,
                Subtree& out) const;

  const BuildContext& ctx_;
  const LocalTriangles& local_;
};

void SweepBuilder::leaf(const Arena& arena, const SweepNode& node, Subtree& out) const {
  if (node.count > kMaxPayload || out.indices.size() > 0xFFFFFFFFu - node.count)
    throw std::length_error("kd-tree: too many triangle references");
  out.nodes.push_back(makeLeaf(static_cast<std::uint32_t>(node.count),
                               static_cast<std::uint32_t>(out.indices.size())));
  const Event* list = arena.events.at(0) + node.begin[0];
  for (std::size_t i = 0; i < node.size[0]; ++i)
    if (list[i].type() != EventType::End) out.indices.push_back(local_.id[list[i].tri()]);
}

/// Classifies the node's triangles against the plane (Wald & Havran, Algorithm 5: a triangle whose
/// end is at or below p is left only, one whose start is at or above p right only, one in the plane
/// goes to the side the sweep chose, the rest straddle), counts the one-sided ones and lists the
/// straddlers.
void SweepBuilder::classify(Arena& arena, const SweepNode& node, const SplitChoice& s,
                            SweepNode& left, SweepNode& right) const {
  std::uint8_t* flags = arena.flags.data();
  const std::uint32_t p = orderedBits(s.pos);
  const Event* onAxis = arena.events.at(0) + node.begin[s.axis];
  const std::size_t size = node.size[s.axis];
  // Without branches: the events come in position order, but their types in no order the branch
  // predictor can follow. The flags are kBoth (0) before, and each triangle gets kLeft (1) or
  // kRight (2) from one of its events at most.
  for (std::size_t i = 0; i < size; ++i) {
    const Event e = onAxis[i];
    const std::uint32_t k = e.posKey();
    const EventType type = e.type();
    const bool planar = type == EventType::Planar;
    const bool planarLeft = k < p || (k == p && s.planarLeft);
    const unsigned goesLeft = (type == EventType::End && k <= p) | (planar && planarLeft);
    const unsigned goesRight = (type == EventType::Start && k >= p) | (planar && !planarLeft);
    flags[e.tri()] |= static_cast<std::uint8_t>(goesLeft | (goesRight << 1));
  }
  // One start or planar event per triangle; the list of straddlers written past its end unless
  // the event's triangle straddles.
  std::vector<std::uint32_t>& straddlers = arena.straddlers;
  straddlers.resize(size);
  std::size_t m = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const Event e = onAxis[i];
    const bool counted = e.type() != EventType::End;
    const std::uint8_t f = flags[e.tri()];
    left.count += counted & (f == kLeft);
    right.count += counted & (f == kRight);
    straddlers[m] = e.tri();
    m += counted & (f == kBoth);
  }
  straddlers.resize(m);
}

/// Perfect splits: each straddling triangle's events in a child come from its clipped bounds.
/// These few events are sorted on their own, each list ending in a sentinel above every event.
void SweepBuilder::clipStraddlers(Arena& arena, const SweepNode& node, const SplitChoice& s,
                                  SweepNode (&child)[2]) const {
  Event buffer[2];
  for (auto& lists : arena.fresh)
    for (EventList& f : lists) f.clear();
  for (std::uint32_t t : arena.straddlers) {
    const SplitBounds parts = clipTriangleBoundsSplit(local_.tris[t], node.box, s.axis, s.pos);
    for (int c = 0; c < 2; ++c) {
      const Aabb& b = c == 0 ? parts.left : parts.right;
      if (b.empty()) continue;
      ++child[c].count;
      // push_back, not a range insert: that called memcpy for one or two events.
      for (int a = 0; a < 3; ++a) {
        const std::size_t k = writeEvents(buffer, t, b, a);
        arena.fresh[c][a].push_back(buffer[0]);
        if (k == 2) arena.fresh[c][a].push_back(buffer[1]);
      }
    }
  }
  for (int c = 0; c < 2; ++c) {
    for (EventList& f : arena.fresh[c]) {
      arena.sort(f.data(), f.size());
      f.push_back(Event{});
      f.back().key = ~std::uint64_t{0};  // no event's: its position bits would be a NaN's
    }
  }
}

/// Copies the one-sided events, in order, to the children's lists (pushed onto the arena), and
/// merges the straddlers' sorted events in as it goes: one pass per axis and no merge pass.
void SweepBuilder::distribute(Arena& arena, const SweepNode& node, SweepNode (&child)[2]) const {
  const std::size_t room = 2 * arena.straddlers.size();
  for (int a = 0; a < 3; ++a)
    for (SweepNode& c : child) c.begin[a] = arena.push(node.size[a] + room);
  const std::uint8_t* flags = arena.flags.data();
  Event* events = arena.events.at(0);
  for (int a = 0; a < 3; ++a) {
    const Event* src = events + node.begin[a];
    Event* l = events + child[0].begin[a];
    Event* r = events + child[1].begin[a];
    const Event* fl = arena.fresh[0][a].data();
    const Event* fr = arena.fresh[1][a].data();
    std::size_t nl = 0, nr = 0;
    for (std::size_t i = 0; i < node.size[a]; ++i) {
      const Event e = src[i];
      // Rarely taken: the next clipped event of a child comes before this one.
      while (fl->key < e.key) l[nl++] = *fl++;
      while (fr->key < e.key) r[nr++] = *fr++;
      const std::uint8_t f = flags[e.tri()];
      l[nl] = e;
      r[nr] = e;
      nl += f == kLeft;
      nr += f == kRight;
    }
    for (; fl->key != ~std::uint64_t{0}; ++fl) l[nl++] = *fl;
    for (; fr->key != ~std::uint64_t{0}; ++fr) r[nr++] = *fr;
    child[0].size[a] = nl;
    child[1].size[a] = nr;
  }
}

void SweepBuilder::split(Arena& arena, const SweepNode& node, const SplitChoice& s,
                         SweepNode (&child)[2]) const {
  classify(arena, node, s, child[0], child[1]);
  child[0].box = node.box;
  child[1].box = node.box;
  child[0].box.hi[s.axis] = s.pos;
  child[1].box.lo[s.axis] = s.pos;
  clipStraddlers(arena, node, s, child);
  distribute(arena, node, child);
  // The flags are all kBoth again for the next split on this thread.
  const Event* onAxis = arena.events.at(0) + node.begin[s.axis];
  for (std::size_t i = 0; i < node.size[s.axis]; ++i) arena.flags[onAxis[i].tri()] = kBoth;
}

void SweepBuilder::build(Arena& arena, const SweepNode& node, int depth, Subtree& out) const {
  SplitChoice s;
  if (node.count > 0 && depth < ctx_.maxDepth) {
    const Event* events = arena.events.at(0);
    const EventSpan spans[3] = {{events + node.begin[0], node.size[0]},
                                {events + node.begin[1], node.size[1]},
                                {events + node.begin[2], node.size[2]}};
    s = findBestSplit(spans, node.box, node.count, ctx_.config);
  }
  // Automatic termination (Wald & Havran §4.4): split only where the SAH expects a gain.
  if (!s.found || s.cost > double(ctx_.config.intersectionCost) * double(node.count)) {
    leaf(arena, node, out);
    return;
  }
  if (s.nl == 0 || s.nr == 0) {
    cutEmpty(arena, node, s, depth, out);
    return;
  }
  const std::size_t mark = arena.events.top;
  SweepNode child[2];
  split(arena, node, s, child);
  TaskPool* pool = ctx_.forkFor(node.count);
  const std::size_t self = out.nodes.size();
  out.nodes.push_back(0);
  std::uint32_t above;
  if (pool == nullptr) {
    above = forkChildren(
        nullptr, out, [&](Subtree& o) { build(arena, child[0], depth + 1, o); },
        [&](Subtree& o) { build(arena, child[1], depth + 1, o); });
  } else {
    // The upper child's lists are copied to an arena of its own before the job is queued.
    Arena own(arena.flags.size(), kEventRoomPerTriangle * node.count, ctx_.memory);
    SweepNode moved = child[1];
    for (int a = 0; a < 3; ++a) {
      moved.begin[a] = own.push(child[1].size[a]);
      std::copy_n(arena.events.at(0) + child[1].begin[a], child[1].size[a],
                  own.events.at(0) + moved.begin[a]);
    }
    above = forkChildren(
        pool, out, [&](Subtree& o) { build(arena, child[0], depth + 1, o); },
        [&](Subtree& o) { build(own, moved, depth + 1, o); });
  }
  out.nodes[self] = makeInterior(s.axis, s.pos, above);
  arena.events.top = mark;
}

/// A plane with every triangle on one side (W&H's empty-space cut: about 40% of the splits on the
/// 1M bunnies): the other child is an empty leaf, and this one has the node's lists as they are,
/// so nothing is classified, copied or clipped.
void SweepBuilder::cutEmpty(Arena& arena, const SweepNode& node, const SplitChoice& s, int depth,
                            Subtree& out) const {
  SweepNode full = node;
  (s.nl == 0 ? full.box.lo : full.box.hi)[s.axis] = s.pos;
  const std::size_t self = out.nodes.size();
  out.nodes.push_back(0);
  const auto emptyLeaf = [&] {
    out.nodes.push_back(makeLeaf(0, static_cast<std::uint32_t>(out.indices.size())));
  };
  if (s.nl == 0) emptyLeaf();
  const auto above = static_cast<std::uint32_t>(s.nl == 0 ? out.nodes.size() : self + 1);
  build(arena, full, depth + 1, out);
  if (s.nl != 0) {
    const auto emptyAbove = static_cast<std::uint32_t>(out.nodes.size());
    emptyLeaf();
    out.nodes[self] = makeInterior(s.axis, s.pos, emptyAbove);
  } else {
    out.nodes[self] = makeInterior(s.axis, s.pos, above);
  }
  if (out.nodes.size() > kMaxPayload) throw std::length_error("kd-tree: too many nodes");
}

/// Sorts in chunks on the build's threads and merges them: at a large sweep root this sort is the
/// one step that is not split among subtrees. The keys are distinct, so the result is the one
/// sorted order whatever the chunks.
void parallelSort(const BuildContext& ctx, Event* list, std::size_t n) {
  const int chunks = ctx.pool == nullptr
                         ? 1
                         : static_cast<int>(std::clamp<std::size_t>(
                               ctx.threads, 1, std::max<std::size_t>(n / 65536, 1)));
  parallelFor(ctx.pool, chunks, n,
              [&](std::size_t begin, std::size_t end) { std::sort(list + begin, list + end); });
  for (int c = 1; c < chunks; ++c)
    std::inplace_merge(list, list + n * c / chunks, list + n * (c + 1) / chunks);
}

}  // namespace

void sweepBuild(const BuildContext& ctx, const Ref* refs, std::size_t n, const Aabb& box, int depth,
                Subtree& out) {
  // An empty child of a binned split (20,851 of the 1M grid's 55,742 sweep roots) is an empty
  // leaf: no copies, no arena.
  if (n == 0) {
    out.nodes.push_back(makeLeaf(0, static_cast<std::uint32_t>(out.indices.size())));
    return;
  }
  LocalTriangles local;
  local.id.resize(n);
  local.tris.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    local.id[i] = refs[i].tri;
    local.tris[i] = ctx.tris[refs[i].tri];
  }
  const std::size_t localBytes = n * (sizeof(std::uint32_t) + sizeof(Triangle));
  ctx.memory.add(localBytes);
  {
    Arena arena(n, kEventRoomPerTriangle * n, ctx.memory);
    SweepNode root;
    root.box = box;
    root.count = n;
    for (int a = 0; a < 3; ++a) {
      root.begin[a] = arena.push(2 * n);
      Event* list = arena.events.at(0) + root.begin[a];
      for (std::size_t i = 0; i < n; ++i)
        root.size[a] +=
            writeEvents(list + root.size[a], static_cast<std::uint32_t>(i), refs[i].box, a);
      if (root.size[a] > kMergeSortMax)
        parallelSort(ctx, list, root.size[a]);
      else
        arena.sort(list, root.size[a]);
    }
    SweepBuilder(ctx, local).build(arena, root, depth, out);
  }
  ctx.memory.remove(localBytes);
}

}  // namespace kdt::detail
