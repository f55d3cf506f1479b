// The thread pool (src/core/thread_pool.h): every task of every run is run exactly once, and
// run() returns only when all are done, for any thread count, through runs in quick succession
// (workers spinning), after pauses long enough for the workers to sleep, and past the 65,535
// tasks one run word holds; run_parts runs each part once, on its own thread when that thread
// is there, and its splits follow how fast each thread ran its part (the learning rule against
// its closed form).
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

// The learning rule against its closed form. Thread 1 three times as slow a unit as thread 0:
// a split that balances them gives thread 0 3/4. From even shares one step moves a quarter of
// the way (0.5 + 0.25 (0.75 - 0.5) = 0.5625, exact in binary); each step after takes the split
// it made, so the distance to 3/4 shrinks by 3/4 a step and is below 1e-9 after 80 steps. A
// thread 100 times as slow keeps kSplitMinShare of an even share (0.125 of 2), the others
// giving the lift up in proportion to what they hold above the floor. Parts under
// kSplitMinUnits or untimed teach nothing.
TEST(ThreadPool, SplitLearnsTheThreadsSpeeds) {
    auto learn = [](std::vector<double> share, std::vector<double> s_a_unit, int steps) {
        const std::size_t total = 1'000'000;
        for (int r = 0; r < steps; ++r) {
            std::vector<std::size_t> sizes(share.size());
            std::vector<double> seconds(share.size());
            for (std::size_t k = 0; k < share.size(); ++k) {
                sizes[k] = static_cast<std::size_t>(share[k] * total);
                seconds[k] = static_cast<double>(sizes[k]) * s_a_unit[k];
            }
            EXPECT_TRUE(learn_shares(share, sizes, seconds));
        }
        return share;
    };
    EXPECT_EQ(learn({0.5, 0.5}, {1e-9, 3e-9}, 1)[0], 0.5625);
    EXPECT_NEAR(learn({0.5, 0.5}, {1e-9, 3e-9}, 80)[0], 0.75, 1e-5); // sizes rounded to 1e-6 of the total
    EXPECT_NEAR(learn({0.5, 0.5}, {3e-9, 1e-9}, 80)[0], 0.25, 1e-5);
    const std::vector<double> floored = learn({0.5, 0.5}, {1e-9, 100e-9}, 80);
    EXPECT_DOUBLE_EQ(floored[1], 0.5 * kSplitMinShare);
    EXPECT_NEAR(floored[0], 1.0 - 0.5 * kSplitMinShare, 1e-12);
    // Three threads, the third 100 times as slow: it is lifted to the floor of 1/12, the
    // first two (equally fast) keep equal shares, and the three still sum to 1.
    const std::vector<double> three = learn({1.0 / 3, 1.0 / 3, 1.0 / 3}, {1e-9, 1e-9, 100e-9}, 80);
    EXPECT_DOUBLE_EQ(three[2], kSplitMinShare / 3);
    EXPECT_NEAR(three[0], three[1], 1e-12);
    EXPECT_NEAR(three[0] + three[1] + three[2], 1.0, 1e-12);

    std::vector<double> share{0.5, 0.5};
    const std::vector<std::size_t> small{kSplitMinUnits - 1, 5000};
    EXPECT_FALSE(learn_shares(share, small, std::vector<double>{1e-3, 1e-3}));
    const std::vector<std::size_t> sizes{5000, 5000};
    EXPECT_FALSE(learn_shares(share, sizes, std::vector<double>{0.0, 1e-3}));
    EXPECT_EQ(share, (std::vector<double>{0.5, 0.5}));
}

// run_parts times each part and feeds the rule: thread 1's part sleeps 50 ms, thread 0's 1 ms
// (long enough for the worker to take its own part meanwhile), so once a run has each part on
// its own thread the next split gives thread 0 more than half. Only the direction is checked:
// it fails only if the 1 ms sleep overruns the 50 ms one by 49 ms. A run in which another
// thread took a part learns nothing, so the runs go on until one learns (at most 50).
TEST(ThreadPool, RunPartsLearnsFromItsPartsTimes) {
    ThreadPool pool(2);
    static const char site = 0;
    const std::vector<std::size_t> sizes{1000, 1000};
    for (int r = 0; r < 50 && pool.split(&site, 2000)[1] == 1000; ++r)
        pool.run_parts(&site, sizes,
                       [&](std::size_t k) { std::this_thread::sleep_for(std::chrono::milliseconds(k == 1 ? 50 : 1)); });
    EXPECT_GT(pool.split(&site, 2000)[1], 1000u);
    static const char other = 0;
    EXPECT_EQ(pool.split(&other, 2000)[1], 1000u); // each site learns apart
}

} // namespace
} // namespace vbx
