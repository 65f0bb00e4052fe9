// The merge sort of the sweep roots' event lists (kdtree/src/event_sort.h) against std::sort, on
// lengths around every power of two it pads to and on keys that share their position bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "event_sort.h"

namespace kdt::detail {
namespace {

/// `n` distinct event keys in random order; with `fewPositions`, most share a position and differ
/// only in type and triangle, as the events of a planar or tessellated scene do.
std::vector<Event> randomEvents(std::size_t n, bool fewPositions, std::mt19937& rng) {
  std::uniform_real_distribution<float> pos(-1e3f, 1e3f);
  std::vector<Event> events;
  for (std::uint32_t tri = 0; events.size() < n; ++tri) {
    const float p = fewPositions ? float(rng() % 3) : pos(rng);
    events.emplace_back(p, tri, static_cast<EventType>(rng() % 3));
  }
  std::shuffle(events.begin(), events.end(), rng);
  return events;
}

TEST(EventSort, MatchesStdSortOnEveryLengthUpTo300) {
  std::mt19937 rng(11);
  for (bool few : {false, true})
    for (std::size_t n = 0; n <= 300; ++n) {
      std::vector<Event> events = randomEvents(n, few, rng), expected = events;
      std::sort(expected.begin(), expected.end());
      std::vector<Event> scratch(sortScratchSize(n));
      sortEvents(events.data(), n, scratch.data());
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(events[i].key, expected[i].key)
            << "n = " << n << ", few positions " << few << ", first difference at " << i;
    }
}

TEST(EventSort, MatchesStdSortAroundTheMergeSortLimit) {
  std::mt19937 rng(12);
  for (std::size_t n : {kMergeSortMax - 1, kMergeSortMax, kMergeSortMax + 1, 3 * kMergeSortMax}) {
    std::vector<Event> events = randomEvents(n, false, rng), expected = events;
    std::sort(expected.begin(), expected.end());
    std::vector<Event> scratch(sortScratchSize(n));
    sortEvents(events.data(), n, scratch.data());
    ASSERT_TRUE(std::equal(events.begin(), events.end(), expected.begin(),
                           [](Event a, Event b) { return a.key == b.key; }))
        << "n = " << n;
  }
}

}  // namespace
}  // namespace kdt::detail
