#include "binned_sah.h"

namespace kdt::detail {

BinCounts::BinCounts(const Aabb& box, const Config& config)
    : box_(box), bins_(std::clamp(config.bins, 2, kMaxBins)) {
  origin_ = scale4_ = Float4{};
  for (int a = 0; a < 3; ++a) {
    origin_[a] = box.lo[a];
    scale4_[a] = box.hi[a] > box.lo[a] ? float(bins_) / (box.hi[a] - box.lo[a]) : 0.0f;
  }
  last_ = Int4{} + (bins_ - 1);
}

void BinCounts::merge(const BinCounts& other) {
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < bins_; ++j) {
      starts_[a][j] += other.starts_[a][j];
      ends_[a][j] += other.ends_[a][j];
    }
}

SplitChoice BinCounts::best(std::size_t n, const Config& config) const {
  SplitChoice best;
  const Vec3 e = box_.extent();
  if (!(2.0 * (double(e.x) * e.y + double(e.y) * e.z + double(e.z) * e.x) > 0.0)) return best;
  for (int a = 0; a < 3; ++a) {
    if (!(box_.hi[a] > box_.lo[a])) continue;
    const AxisCost cost(config, box_, a);
    const double width = (double(box_.hi[a]) - box_.lo[a]) / bins_;
    // Plane j lies between bins j − 1 and j: N_L counts the starts below it, N_R the ends above.
    std::size_t nl = 0, nr = n;
    for (int j = 1; j < bins_; ++j) {
      nl += starts_[a][j - 1];
      nr -= ends_[a][j - 1];
      const float p = static_cast<float>(box_.lo[a] + width * j);
      if (!(p > box_.lo[a] && p < box_.hi[a])) continue;
      const double c = cost(p, nl, nr);
      if (!best.found || c < best.cost) best = {true, a, p, false, c, nl, nr};
    }
  }
  return best;
}

SplitChoice findBinnedSplit(const Ref* refs, std::size_t n, const Aabb& box, const Config& config) {
  BinCounts counts(box, config);
  for (std::size_t i = 0; i < n; ++i) counts.add(refs[i].box);
  return counts.best(n, config);
}

std::pair<std::size_t, std::size_t> partitionRefs(Ref* refs, std::size_t n,
                                                  const std::vector<Triangle>& tris,
                                                  const SplitChoice& s, const Aabb& box,
                                                  Ref* right) {
  std::size_t nl = 0, nr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Ref r = refs[i];
    splitRef(
        r, tris[r.tri], s, box, [&](const Ref& c) { refs[nl++] = c; },
        [&](const Ref& c) { right[nr++] = c; });
  }
  return {nl, nr};
}

}  // namespace kdt::detail
