#pragma once
// Independent per-item decisions on every core oneTBB offers (built with TBB), or in one
// loop. Each item's decision depends on that item alone and its result goes to its own
// slot, so the outcome is the same as the serial loop's whatever the schedule.

#include <algorithm>
#include <atomic>
#include <cstddef>

#include "tents/number/sign.hpp"

#ifdef TENTS_CERTIFY_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#endif

namespace tents::verify::detail {

// body(begin, end) over chunks of [0, count), each of at least `grain` items (but the last). The
// filter statistics (thread-local) that the chunks add on any thread are moved to the calling
// thread's, so that the report counts the same decisions as a serial run.
template <class Body>
void parallel_chunks(std::size_t count, const Body& body, std::size_t grain = 1024) {
#ifdef TENTS_CERTIFY_TBB
  std::atomic<unsigned long long> filter{0}, exact{0}, rational{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      const FilterStats before = filter_stats();
                      body(range.begin(), range.end());
                      FilterStats& after = filter_stats();
                      filter += after.decided_by_filter - before.decided_by_filter;
                      exact += after.needed_exact - before.needed_exact;
                      rational += after.needed_rational - before.needed_rational;
                      after = before;
                    });
  FilterStats& mine = filter_stats();
  mine.decided_by_filter += filter;
  mine.needed_exact += exact;
  mine.needed_rational += rational;
#else
  (void)grain;
  body(std::size_t{0}, count);
#endif
}

// body(block, begin, end) over the blocks [block * size, min((block + 1) * size, count)):
// the same blocks whatever the schedule, so that per-block results joined in block order are
// the serial loop's.
template <class Body>
void parallel_blocks(std::size_t count, std::size_t size, const Body& body) {
  const std::size_t blocks = (count + size - 1) / size;
  parallel_chunks(
      blocks,
      [&](std::size_t first, std::size_t last) {
        for (std::size_t b = first; b < last; ++b)
          body(b, b * size, std::min(count, (b + 1) * size));
      },
      1);
}

// Sorts [first, last) by `less`, on every core with oneTBB. `less` must order the values
// totally (equivalent values identical), so that the unstable sort's result is the one
// sorted sequence whatever the schedule.
template <class Iterator, class Less>
void parallel_sort(Iterator first, Iterator last, const Less& less) {
#ifdef TENTS_CERTIFY_TBB
  tbb::parallel_sort(first, last, less);
#else
  std::sort(first, last, less);
#endif
}

}  // namespace tents::verify::detail
