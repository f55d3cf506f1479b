#include "thread_pool.h"

#include <algorithm>

namespace vbx {

namespace {
// Spins before a worker sleeps, or before the caller yields while it waits: a step runs
// several short parallel stages in a row, and waking a sleeping thread costs more than a stage
// of a small scene.
constexpr int kSpins = 20000;

constexpr std::uint64_t kTaskMask = 0xffff;
std::uint64_t tasks_of(std::uint64_t run) { return (run >> 16) & kTaskMask; }
std::uint64_t next_of(std::uint64_t run) { return run & kTaskMask; }
} // namespace

ThreadPool::ThreadPool(unsigned threads) {
    for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_.store(true);
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

unsigned ThreadPool::hardware_threads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

// Take tasks of the current run until none are left. A successful compare-and-swap leaves a
// task of this run unfinished, so the run cannot end (nor fn_ change) before it is done.
void ThreadPool::drain() {
    std::uint64_t run = run_.load(std::memory_order_acquire);
    for (;;) {
        if (next_of(run) >= tasks_of(run)) return;
        if (!run_.compare_exchange_weak(run, run + 1, std::memory_order_acquire, std::memory_order_acquire))
            continue; // `run` holds the word as it is now
        (*fn_)(static_cast<std::size_t>(next_of(run)));
        finished_.fetch_add(1, std::memory_order_release);
        run = run_.load(std::memory_order_acquire);
    }
}

void ThreadPool::work() {
    std::uint32_t seen = 0;
    for (;;) {
        bool found = false;
        for (int spin = 0; spin < kSpins && !found; ++spin) {
            found = generation_of(run_.load(std::memory_order_acquire)) != seen;
            if (!found) __builtin_ia32_pause();
        }
        if (!found) {
            // Counted as a sleeper before the run is looked at again, both sequentially
            // consistent: run() publishes, then looks for sleepers, so either it wakes this
            // thread or this thread sees the run.
            std::unique_lock lock(mutex_);
            sleepers_.fetch_add(1);
            wake_.wait(lock, [&] { return stop_.load() || generation_of(run_.load()) != seen; });
            sleepers_.fetch_sub(1);
        }
        if (stop_.load()) return;
        seen = generation_of(run_.load(std::memory_order_acquire));
        drain();
    }
}

void ThreadPool::run(std::size_t tasks, const std::function<void(std::size_t)>& fn) {
    if (workers_.empty() || tasks == 1) {
        for (std::size_t t = 0; t < tasks; ++t) fn(t);
        return;
    }
    for (std::size_t first = 0; first < tasks; first += kMaxTasks) {
        const std::size_t count = std::min(kMaxTasks, tasks - first);
        if (first == 0) {
            run_batch(count, fn);
        } else {
            const std::function<void(std::size_t)> shifted = [&](std::size_t t) { fn(first + t); };
            run_batch(count, shifted);
        }
    }
}

void ThreadPool::run_batch(std::size_t tasks, const std::function<void(std::size_t)>& fn) {
    fn_ = &fn;
    finished_.store(0, std::memory_order_relaxed);
    const std::uint64_t generation = static_cast<std::uint64_t>(generation_of(run_.load()) + 1u);
    run_.store(generation << 32 | static_cast<std::uint64_t>(tasks) << 16); // publishes fn_ (seq_cst)
    if (sleepers_.load() > 0) {
        std::lock_guard lock(mutex_);
        wake_.notify_all();
    }
    drain();
    // The caller's own tasks are done; the workers' last ones usually end within microseconds.
    for (int spin = 0; finished_.load(std::memory_order_acquire) != tasks; ++spin) {
        if (spin < kSpins)
            __builtin_ia32_pause();
        else
            std::this_thread::yield();
    }
}

} // namespace vbx
