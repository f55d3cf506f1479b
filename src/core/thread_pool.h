#pragma once
// A fixed set of worker threads that run `for task in [0, n): fn(task)` and wait for all.
// Which thread runs which task is not fixed, so callers give each task its own data: results
// then do not depend on the thread count.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <unordered_map>
#include <vector>

namespace vbx {

class ThreadPool {
public:
    /// `threads` in total, counting the caller; 1 runs everything on the caller.
    explicit ThreadPool(unsigned threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }
    /// Run fn(0) … fn(tasks - 1) across the threads; returns when all are done.
    void run(std::size_t tasks, const std::function<void(std::size_t)>& fn);

    // Parts split by the threads' speeds. A stage that hands out one part a thread keeps each
    // thread's data in its own cache, but with equal parts it waits for its slowest thread: a
    // core that another program shares, a slower core, or a part whose rows hold more
    // contacts. So each stage (its `site`: the address of a static of its own) learns how
    // fast each thread ran its part, in the stage's own unit of work, and splits the next run
    // so that all finish together. Which thread runs which part never changes a result: the
    // callers' parts are independent.

    /// Run part(k) for k in [0, threads()), part k on thread k (the caller is thread 0) unless
    /// that thread is not there to take it in time, and learn from the parts' `sizes` and
    /// times for `site` (nullptr: learn nothing). Any other number of parts runs as run().
    void run_parts(const void* site, std::span<const std::size_t> sizes, const std::function<void(std::size_t)>& part);
    /// threads() + 1 boundaries from 0 to `total`, splitting it by what `site` learnt.
    std::vector<std::size_t> split(const void* site, std::size_t total);
    /// fn(k, begin, end) over [0, n) split by split(site, n), one part a thread, through
    /// run_parts; in `tasks` equal chunks through run() when tasks < threads().
    void run_split(const void* site, std::size_t n, std::size_t tasks,
                   const std::function<void(std::size_t, std::size_t, std::size_t)>& fn);
    /// From now on every split by these fractions (one a thread, summing to 1), learning
    /// nothing; empty: learn again. For tests that a result does not depend on the split.
    void fix_shares(std::vector<double> shares);

    /// The machine's hardware threads (at least 1).
    static unsigned hardware_threads();

private:
    // A run is one word, claimed from without a lock: its generation (high 32 bits), its
    // number of tasks (16 bits) and the next task to hand out (low 16 bits). A thread takes a
    // task by one compare-and-swap that checks all three, so it can never take one of a run
    // that has ended or of the next run, whose function it has not seen.
    static constexpr std::size_t kMaxTasks = 0xffff;
    static std::uint32_t generation_of(std::uint64_t run) { return static_cast<std::uint32_t>(run >> 32); }

    void work();
    void drain();
    void run_batch(std::size_t tasks, const std::function<void(std::size_t)>& fn);

    std::vector<double>& shares_of(const void* site); // made even on first use

    std::vector<std::thread> workers_;

    // Each site's fractions of a split, one a thread, summing to 1; written by the caller only.
    std::unordered_map<const void*, std::vector<double>> shares_;
    std::vector<double> fixed_shares_;
    // A run_parts run: which parts are taken (bit k), each part's time and whether its own
    // thread ran it.
    alignas(64) std::atomic<std::uint64_t> claimed_{0};
    std::vector<double> part_time_;
    std::vector<unsigned char> part_own_;
    const std::function<void(std::size_t)>* fn_ = nullptr; // written before the run is published
    alignas(64) std::atomic<std::uint64_t> run_{0};
    alignas(64) std::atomic<std::size_t> finished_{0};
    // Workers that found no run after spinning sleep on wake_; run() wakes them when any do.
    alignas(64) std::atomic<int> sleepers_{0};
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::condition_variable wake_;
};

/// One step of a split's learning (ThreadPool::run_parts): `share` (one a thread, summing to
/// 1) moves kSplitLearningRate of the way to the fractions of the threads' speeds, where
/// thread k ran sizes[k] units in seconds[k], then no share is left below kSplitMinShare of an
/// even one. Returns false and leaves `share` as it was when a part is under kSplitMinUnits or
/// its time is not positive (too small to time).
bool learn_shares(std::span<double> share, std::span<const std::size_t> sizes, std::span<const double> seconds);

} // namespace vbx
