#include "thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "constants.h"

namespace vbx {

namespace {
// Spins before a worker sleeps, or before the caller yields while it waits: a step runs
// several short parallel stages in a row, and waking a sleeping thread costs more than a stage
// of a small scene.
constexpr int kSpins = 20000;

constexpr std::uint64_t kTaskMask = 0xffff;
std::uint64_t tasks_of(std::uint64_t run) { return (run >> 16) & kTaskMask; }
std::uint64_t next_of(std::uint64_t run) { return run & kTaskMask; }

// Which pool's worker this thread is, and its index there (the caller of any pool is 0).
thread_local const ThreadPool* tl_pool = nullptr;
thread_local unsigned tl_index = 0;
} // namespace

ThreadPool::ThreadPool(unsigned threads) {
    for (unsigned i = 1; i < threads; ++i)
        workers_.emplace_back([this, i] {
            tl_pool = this;
            tl_index = i;
            work();
        });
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

std::vector<double>& ThreadPool::shares_of(const void* site) {
    std::vector<double>& share = shares_[site];
    if (share.size() != threads()) share.assign(threads(), 1.0 / threads());
    return share;
}

void ThreadPool::fix_shares(std::vector<double> shares) {
    if (!shares.empty() && shares.size() != threads()) throw std::invalid_argument("fix_shares: one share a thread");
    fixed_shares_ = std::move(shares);
}

std::vector<std::size_t> ThreadPool::split(const void* site, std::size_t total) {
    const std::vector<double>& share = fixed_shares_.empty() ? shares_of(site) : fixed_shares_;
    const std::size_t t = threads();
    std::vector<std::size_t> bounds(t + 1, 0);
    double sum = 0.0;
    for (std::size_t k = 1; k < t; ++k) {
        sum += share[k - 1];
        const auto at = static_cast<std::size_t>(std::llround(std::clamp(sum, 0.0, 1.0) * static_cast<double>(total)));
        bounds[k] = std::clamp(at, bounds[k - 1], total);
    }
    bounds[t] = total;
    return bounds;
}

void ThreadPool::run_parts(const void* site, std::span<const std::size_t> sizes,
                           const std::function<void(std::size_t)>& part) {
    const std::size_t t = threads();
    if (t == 1 || t > 64 || sizes.size() != t) {
        run(sizes.size(), part);
        return;
    }
    claimed_.store(0, std::memory_order_relaxed);
    part_time_.assign(t, 0.0);
    part_own_.assign(t, 0);
    run(t, [&](std::size_t) {
        // This thread's own part, or, if another thread took it, the first part nobody has.
        const std::size_t own = tl_pool == this ? tl_index : 0;
        std::size_t k = own;
        if (claimed_.fetch_or(std::uint64_t{1} << k) & (std::uint64_t{1} << k))
            for (k = 0; claimed_.fetch_or(std::uint64_t{1} << k) & (std::uint64_t{1} << k); ++k) {
            }
        const auto start = std::chrono::steady_clock::now();
        part(k);
        part_time_[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        part_own_[k] = k == own;
    });
    if (!site || !fixed_shares_.empty()) return;
    // A part run by another thread teaches nothing of its own thread's speed.
    for (std::size_t k = 0; k < t; ++k)
        if (!part_own_[k]) return;
    learn_shares(shares_of(site), sizes, part_time_);
}

bool learn_shares(std::span<double> share, std::span<const std::size_t> sizes, std::span<const double> seconds) {
    const std::size_t t = share.size();
    if (sizes.size() != t || seconds.size() != t || t == 0) return false;
    // Thread k ran sizes[k] units at sizes[k]/seconds[k] units a second; the shares move part
    // of the way to those speeds' fractions (once all take equal times they stay). A part too
    // small to time teaches nothing.
    double speed_sum = 0.0;
    for (std::size_t k = 0; k < t; ++k) {
        if (sizes[k] < kSplitMinUnits || !(seconds[k] > 0.0)) return false;
        speed_sum += static_cast<double>(sizes[k]) / seconds[k];
    }
    for (std::size_t k = 0; k < t; ++k)
        share[k] += kSplitLearningRate * (static_cast<double>(sizes[k]) / seconds[k] / speed_sum - share[k]);
    // Shares below the floor are lifted to it, the others giving up the difference in
    // proportion to what they hold above it (t × floor ≤ 1, so they hold enough).
    const double floor = kSplitMinShare / static_cast<double>(t);
    double lifted = 0.0, above = 0.0;
    for (double& f : share) {
        if (f < floor)
            lifted += floor - f, f = floor;
        else
            above += f - floor;
    }
    if (lifted > 0.0)
        for (double& f : share)
            if (f > floor) f -= lifted * (f - floor) / above;
    return true;
}

void ThreadPool::run_split(const void* site, std::size_t n, std::size_t tasks,
                           const std::function<void(std::size_t, std::size_t, std::size_t)>& fn) {
    if (tasks < threads()) {
        run(tasks, [&](std::size_t k) { fn(k, k * n / tasks, (k + 1) * n / tasks); });
        return;
    }
    const std::vector<std::size_t> bounds = split(site, n);
    std::vector<std::size_t> sizes(threads());
    for (std::size_t k = 0; k < sizes.size(); ++k) sizes[k] = bounds[k + 1] - bounds[k];
    run_parts(site, sizes, [&](std::size_t k) { fn(k, bounds[k], bounds[k + 1]); });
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
