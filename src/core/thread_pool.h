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
    void work();
    void drain(std::unique_lock<std::mutex>& lock);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* fn_ = nullptr;
    std::size_t tasks_ = 0, next_ = 0, finished_ = 0;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<bool> all_done_{false}; // finished_ == tasks_, readable without the lock
    bool stop_ = false;
};

} // namespace vbx
