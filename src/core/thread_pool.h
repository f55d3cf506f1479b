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
#include <thread>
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

    std::vector<std::thread> workers_;
    const std::function<void(std::size_t)>* fn_ = nullptr; // written before the run is published
    alignas(64) std::atomic<std::uint64_t> run_{0};
    alignas(64) std::atomic<std::size_t> finished_{0};
    // Workers that found no run after spinning sleep on wake_; run() wakes them when any do.
    alignas(64) std::atomic<int> sleepers_{0};
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::condition_variable wake_;
};

} // namespace vbx
