// Sorting a sweep root's event lists, most of them a few hundred events long: there std::sort's
// comparisons are coin tosses to the branch predictor. A bottom-up merge sort whose merges take
// the next event from the front and the back of both runs at once without a branch (the "parity
// merge" of Scandum's quadsort, 2021) measured about twice as fast on 64 to 1,000 keys.
#pragma once

#include <cstddef>

#include "events.h"

namespace kdt::detail {

/// Events at most this many are sorted by sortEvents' merge sort, longer lists by std::sort.
inline constexpr std::size_t kMergeSortMax = 4096;

/// Room sortEvents needs in its scratch buffer for `n` events.
std::size_t sortScratchSize(std::size_t n);

/// Sorts the `n` events at `list`, whose keys must be distinct (the triangle breaks ties, see
/// Event) and below ~0 − kMergeSortMax, using `scratch` (room for sortScratchSize(n) events).
void sortEvents(Event* list, std::size_t n, Event* scratch);

}  // namespace kdt::detail
