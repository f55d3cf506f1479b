#include "thread_pool.h"

namespace vbx {

ThreadPool::ThreadPool(unsigned threads) {
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

unsigned ThreadPool::hardware_threads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

// Take tasks until none are left; the lock is held except while a task runs.
void ThreadPool::drain(std::unique_lock<std::mutex>& lock) {
    while (next_ < tasks_) {
        const std::size_t task = next_++;
        lock.unlock();
        (*fn_)(task);
        lock.lock();
        if (++finished_ == tasks_) {
            all_done_.store(true, std::memory_order_release);
            done_.notify_all();
        }
    }
}

void ThreadPool::work() {
    std::uint64_t seen = 0;
    for (;;) {
        // Spin briefly before sleeping: a step runs several short parallel stages in a row, and
        // waking a sleeping thread costs more than a stage of a small scene.
        for (int spin = 0; spin < 20000 && generation_.load(std::memory_order_acquire) == seen; ++spin)
            __builtin_ia32_pause();
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
        if (stop_) return;
        seen = generation_.load();
        drain(lock);
    }
}

void ThreadPool::run(std::size_t tasks, const std::function<void(std::size_t)>& fn) {
    if (tasks == 0) return;
    if (workers_.empty() || tasks == 1) {
        for (std::size_t t = 0; t < tasks; ++t) fn(t);
        return;
    }
    std::unique_lock lock(mutex_);
    fn_ = &fn;
    tasks_ = tasks;
    next_ = 0;
    finished_ = 0;
    all_done_.store(false, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    wake_.notify_all();
    drain(lock);
    // The caller's own tasks are done; the workers' last ones usually end within microseconds.
    // Spin for them with the lock released rather than sleep: a futex wake-up costs more than
    // a stage of a small scene.
    if (finished_ != tasks_) {
        lock.unlock();
        for (int spin = 0; spin < 20000 && !all_done_.load(std::memory_order_acquire); ++spin) __builtin_ia32_pause();
        lock.lock();
    }
    done_.wait(lock, [&] { return finished_ == tasks_; });
    fn_ = nullptr;
}

} // namespace vbx
