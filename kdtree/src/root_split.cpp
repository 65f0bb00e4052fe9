#include "root_split.h"

#include <optional>

namespace kdt::detail {
namespace {

std::size_t pieceBegin(const RootInput& in, std::size_t k) {
  return partBegin(in.tris.size(), in.parts, k);
}

/// Calls visit(ref) for each usable triangle of piece k, in input order.
template <typename Visit>
void forEachRootRef(const RootInput& in, std::size_t k, Visit visit) {
  for (std::size_t i = pieceBegin(in, k); i < pieceBegin(in, k + 1); ++i)
    if (in.usable[i]) visit(Ref{in.tris[i].bounds(), static_cast<std::uint32_t>(i)});
}

}  // namespace

SplitChoice findRootSplit(const RootInput& in, std::size_t n, const Aabb& box,
                          const Config& config) {
  std::vector<std::optional<BinCounts>> counts(std::size_t(in.parts));
  forEachPart(in.pool, in.parts, [&](std::size_t k) {
    counts[k].emplace(box, config);
    forEachRootRef(in, k, [&](const Ref& r) { counts[k]->add(r.box); });
  });
  for (std::size_t k = 1; k < counts.size(); ++k) counts[0]->merge(*counts[k]);
  return counts[0]->best(n, config);
}

void writeRootRefs(const RootInput& in, Ref* out) {
  std::vector<std::size_t> first(std::size_t(in.parts) + 1, 0);
  for (std::size_t k = 0; k < std::size_t(in.parts); ++k) {
    first[k + 1] = first[k];
    for (std::size_t i = pieceBegin(in, k); i < pieceBegin(in, k + 1); ++i)
      first[k + 1] += in.usable[i];
  }
  forEachPart(in.pool, in.parts, [&](std::size_t k) {
    std::size_t j = first[k];
    forEachRootRef(in, k, [&](const Ref& r) { out[j++] = r; });
  });
}

std::pair<std::size_t, std::size_t> partitionRoot(const RootInput& in, const SplitChoice& s,
                                                  const Aabb& box, Ref* left, Ref* right) {
  const std::size_t parts = std::size_t(in.parts);
  if (parts == 1) {
    std::size_t l = 0, r = 0;
    forEachRootRef(in, 0, [&](const Ref& ref) {
      splitRef(
          ref, in.tris[ref.tri], s, box, [&](const Ref& c) { left[l++] = c; },
          [&](const Ref& c) { right[r++] = c; });
    });
    return {l, r};
  }
  // Two passes: the pieces' counts place each piece's refs behind those of the pieces before.
  std::vector<std::size_t> nl(parts + 1, 0), nr(parts + 1, 0);
  forEachPart(in.pool, in.parts, [&](std::size_t k) {
    forEachRootRef(in, k, [&](const Ref& r) {
      splitRef(
          r, in.tris[r.tri], s, box, [&](const Ref&) { ++nl[k + 1]; },
          [&](const Ref&) { ++nr[k + 1]; });
    });
  });
  for (std::size_t k = 0; k < parts; ++k) {
    nl[k + 1] += nl[k];
    nr[k + 1] += nr[k];
  }
  forEachPart(in.pool, in.parts, [&](std::size_t k) {
    std::size_t l = nl[k], r = nr[k];
    forEachRootRef(in, k, [&](const Ref& ref) {
      splitRef(
          ref, in.tris[ref.tri], s, box, [&](const Ref& c) { left[l++] = c; },
          [&](const Ref& c) { right[r++] = c; });
    });
  });
  return {nl[parts], nr[parts]};
}

}  // namespace kdt::detail
