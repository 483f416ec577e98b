#include "engine/common/parallel_for.h"

#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>

namespace intentscope {
namespace {

TEST(ParallelForTest, VisitsEveryItemExactlyOnce) {
  for (unsigned threads : {1u, 2u, 7u}) {
    std::vector<int> hits(1000, 0);
    ParallelFor(hits.size(), threads, [&](std::size_t i, unsigned worker) {
      EXPECT_LT(worker, threads);
      ++hits[i];
    });
    EXPECT_EQ(std::accumulate(hits.begin(), hits.end(), 0), 1000) << threads << " threads";
    EXPECT_EQ(*std::min_element(hits.begin(), hits.end()), 1);
  }
}

TEST(ParallelForTest, RethrowsTheFirstError) {
  EXPECT_THROW(ParallelFor(100, 2,
                           [](std::size_t i, unsigned) {
                             if (i == 37) throw std::runtime_error("trial 37 is bad");
                           }),
               std::runtime_error);
}

TEST(ParallelForTest, EmptyRangeDoesNothing) {
  int calls = 0;
  ParallelFor(0, 4, [&](std::size_t, unsigned) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace intentscope
