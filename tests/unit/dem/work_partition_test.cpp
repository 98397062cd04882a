// The partition of one parallel loop's particles among the threads: contiguous blocks that
// cover every particle once, equal work per block at equal shares, and shares that move towards
// the faster thread (by a fifth of the way per rebalance, within a factor 4 of an equal share).
#include "cargodyn/dem/work_partition.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <omp.h>
#include <thread>

namespace cargodyn::dem {
namespace {

void expect_cover(const WorkPartition& p, int threads, std::size_t n) {
    std::size_t next = 0;
    for (int t = 0; t < threads; ++t) {
        const auto [first, last] = p.block(t, threads, n);
        EXPECT_EQ(first, next) << "thread " << t;
        EXPECT_LE(first, last);
        next = last;
    }
    EXPECT_EQ(next, n);
}

TEST(WorkPartition, WithoutAnEstimateTheBlocksAreEqual) {
    WorkPartition p;
    for (int threads : {1, 2, 3, 7}) {
        expect_cover(p, threads, 100);
        EXPECT_EQ(p.block(0, threads, 100).second, 100u / threads);
    }
}

TEST(WorkPartition, EqualSharesGiveEqualWork) {
    WorkPartition p;
    const std::size_t n = 1000;
    auto& prefix = p.work_prefix();
    prefix.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + static_cast<double>(i);  // rising work
    p.prepare(2);
    expect_cover(p, 2, n);
    const auto [first, last] = p.block(0, 2, n);
    EXPECT_EQ(first, 0u);
    // the first block holds half the work: i^2/2 = n^2/4, i = n / sqrt 2
    EXPECT_NEAR(static_cast<double>(last), n / std::sqrt(2.0), 1.0);
    EXPECT_NEAR(prefix[last] / prefix[n], 0.5, 2e-3);
}

TEST(WorkPartition, TheSlowerThreadGetsLessWork) {
    omp_set_num_threads(2);
    WorkPartition p;
    p.prepare(2);
    const std::size_t n = 1000;
    auto& prefix = p.work_prefix();  // the same work for every particle
    prefix.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i) prefix[i] = static_cast<double>(i);
    ASSERT_EQ(p.block(0, 2, n).second, 500u);
    int threads_seen = 0;
#pragma omp parallel num_threads(2)
    {
        const WorkPartition::BusyTimer busy(p);
#pragma omp atomic
        ++threads_seen;
        // thread 0 takes twice as long for the same share
        std::this_thread::sleep_for(std::chrono::milliseconds(omp_get_thread_num() == 0 ? 40 : 20));
    }
    ASSERT_EQ(threads_seen, 2) << "the test needs two threads";
    p.rebalance();
    // speeds 1/2 : 1 give a target share of 1/3 for thread 0; a fifth of the way from 1/2:
    // 0.8 x 0.5 + 0.2 / 3 = 0.467. A loaded machine oversleeps by milliseconds: with 40-50 ms
    // against 20-30 ms the share lies in (0.457, 0.486); a move the wrong way, or all the way,
    // falls outside (0.45, 0.49)
    const double share = static_cast<double>(p.block(0, 2, n).second) / n;
    EXPECT_GT(share, 0.45);
    EXPECT_LT(share, 0.49);
    expect_cover(p, 2, n);
    // a rebalance without times (no loop ran) keeps the shares
    p.rebalance();
    EXPECT_NEAR(static_cast<double>(p.block(0, 2, n).second) / n, share, 1e-12);
}

}  // namespace
}  // namespace cargodyn::dem
