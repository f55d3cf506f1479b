// The thread pool (src/core/thread_pool.h): every task of every run is run exactly once, and
// run() returns only when all are done, for any thread count, through runs in quick succession
// (workers spinning), after pauses long enough for the workers to sleep, and past the 65,535
// tasks one run word holds; run_parts runs each part once, on its own thread when that thread
// is there, and its splits follow how fast each thread ran its part.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "constants.h"
#include "thread_pool.h"

namespace vbx {
namespace {

TEST(ThreadPool, RunsEveryTaskOnceAndWaitsForAll) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        ThreadPool pool(threads);
        std::vector<int> runs(70001);
        for (int r = 0; r < 3000; ++r) {
            std::size_t tasks = (r * 7919) % 41;          // 0 to 40
            if (r % 1000 == 999) tasks = runs.size() - 1; // two batches
            std::fill(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(tasks) + 1, 0);
            pool.run(tasks, [&](std::size_t t) { runs[t] += 1; });
            for (std::size_t t = 0; t < tasks; ++t)
                ASSERT_EQ(runs[t], 1) << threads << " threads, run " << r << ", task " << t;
            ASSERT_EQ(runs[tasks], 0) << "a task past the last";
            if (r % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20)); // the workers sleep
        }
    }
}

// Every part of every run_parts run exactly once, whoever takes it: in quick succession, after
// sleeps (a sleeping worker's part is taken by the caller), with parts of 0 units.
TEST(ThreadPool, RunPartsRunsEachPartOnce) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        ThreadPool pool(threads);
        static const char site = 0;
        std::vector<int> runs(threads);
        for (int r = 0; r < 2000; ++r) {
            std::vector<std::size_t> sizes(threads);
            for (unsigned k = 0; k < threads; ++k) sizes[k] = static_cast<std::size_t>((r * 31 + k * 977) % 3000);
            std::fill(runs.begin(), runs.end(), 0);
            pool.run_parts(&site, sizes, [&](std::size_t k) { runs[k] += 1; });
            for (unsigned k = 0; k < threads; ++k) ASSERT_EQ(runs[k], 1) << threads << " threads, run " << r;
            if (r % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20)); // the workers sleep
        }
        // Whatever was learnt, a split covers [0, total) in order.
        for (std::size_t total : {0u, 1u, 7u, 100000u}) {
            const std::vector<std::size_t> b = pool.split(&site, total);
            ASSERT_EQ(b.size(), threads + 1u);
            EXPECT_EQ(b.front(), 0u);
            EXPECT_EQ(b.back(), total);
            EXPECT_TRUE(std::ranges::is_sorted(b));
        }
    }
}

// Fixed shares split as given, a thread with a share of 0 getting an empty part; empty shares
// learn again; a wrong count is refused.
TEST(ThreadPool, FixedSharesSplitAsGiven) {
    ThreadPool pool(3);
    static const char site = 0;
    pool.fix_shares({0.0, 0.25, 0.75});
    EXPECT_EQ(pool.split(&site, 1000), (std::vector<std::size_t>{0, 0, 250, 1000}));
    pool.fix_shares({});
    EXPECT_EQ(pool.split(&site, 999), (std::vector<std::size_t>{0, 333, 666, 999})); // nothing learnt: even
    EXPECT_THROW(pool.fix_shares({0.5, 0.5}), std::invalid_argument);
}

// The split follows the threads' speeds: each part sleeps in proportion to its units, thread
// 1 three times as long a unit as thread 0 at one site and a third as long at another, so a
// balanced split gives thread 0 three quarters of the first site's work and a quarter of the
// second's. Sleeps are wall time, so a busy machine delays them but does not change their
// ratio much; each run moves the shares a quarter of the way, and after 40 runs they are
// within 0.1 of where they settle. A thread 100 times slower keeps kSplitMinShare of an even
// share (0.125 of 2), so that it is still timed.
TEST(ThreadPool, SplitFollowsTheThreadsSpeeds) {
    ThreadPool pool(2);
    static const char slow_second = 0, slow_first = 0, very_slow_second = 0;
    auto learn = [&](const void* site, double us_a_unit_0, double us_a_unit_1) {
        for (int r = 0; r < 40; ++r) {
            const std::vector<std::size_t> b = pool.split(site, 2000);
            const std::vector<std::size_t> sizes{b[1] - b[0], b[2] - b[1]};
            pool.run_parts(site, sizes, [&](std::size_t k) {
                const double us = static_cast<double>(sizes[k]) * (k == 0 ? us_a_unit_0 : us_a_unit_1);
                std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(us)));
            });
        }
        return static_cast<double>(pool.split(site, 2000)[1]) / 2000.0; // thread 0's share
    };
    EXPECT_NEAR(learn(&slow_second, 1.0, 3.0), 0.75, 0.1);
    EXPECT_NEAR(learn(&slow_first, 3.0, 1.0), 0.25, 0.1);
    EXPECT_NEAR(learn(&very_slow_second, 0.2, 20.0), 1.0 - 0.5 * kSplitMinShare, 0.02);
    EXPECT_NEAR(static_cast<double>(pool.split(&slow_second, 2000)[1]) / 2000.0, 0.75, 0.1); // kept apart
}

} // namespace
} // namespace vbx
