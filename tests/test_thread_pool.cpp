// The thread pool (src/core/thread_pool.h): every task of every run is run exactly once, and
// run() returns only when all are done, for any thread count, through runs in quick succession
// (workers spinning), after pauses long enough for the workers to sleep, and past the 65,535
// tasks one run word holds.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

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

} // namespace
} // namespace vbx
