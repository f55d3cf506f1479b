#include "atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

namespace vbx {

namespace {
// The temporaries a signal removes: one slot each, its word a seqlock of (generation << 2 |
// state), state 0 free, 1 being filled, 2 live. A handler copies a live slot's path and unlinks
// the copy only if the word did not change meanwhile, so it never acts on a path half
// overwritten by a thread that reused the slot. A committed file leaves its slot after the
// rename: a signal between the two unlinks a name that no longer exists, which is harmless.
struct TempSlot {
    std::atomic<std::uint64_t> word{0};
    char path[4096];
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "a signal handler reads these words");
TempSlot g_temporaries[kSignalTemporaries];
constexpr std::uint64_t kFree = 0, kFilling = 1, kLive = 2;

int enter_temporary(const std::string& temp) noexcept {
    if (temp.size() >= sizeof(TempSlot::path)) return -1;
    for (int i = 0; i < kSignalTemporaries; ++i) {
        TempSlot& slot = g_temporaries[i];
        std::uint64_t word = slot.word.load(std::memory_order_relaxed);
        if ((word & 3) != kFree) continue;
        const std::uint64_t filling = ((word >> 2) + 1) << 2 | kFilling;
        if (!slot.word.compare_exchange_strong(word, filling, std::memory_order_acquire)) continue;
        std::memcpy(slot.path, temp.c_str(), temp.size() + 1);
        slot.word.store((filling & ~std::uint64_t{3}) | kLive, std::memory_order_release);
        return i;
    }
    return -1;
}

void leave_temporary(int i) noexcept {
    if (i < 0) return;
    TempSlot& slot = g_temporaries[i];
    slot.word.store(slot.word.load(std::memory_order_relaxed) & ~std::uint64_t{3}, std::memory_order_release);
}

// A symlink is written through: the new file replaces its target, and the link stays.
std::string through_links(std::string path) {
    std::error_code ec;
    if (std::filesystem::is_symlink(path, ec)) {
        const auto target = std::filesystem::canonical(path, ec);
        if (!ec) return target.string();
    }
    return path;
}
} // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(through_links(std::move(path))), temp_(path_ + ".tmp." + std::to_string(::getpid())),
      removed_on_signal_(temp_) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + temp_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::remove(temp_.c_str());
}

SignalTemporary::SignalTemporary(const std::string& path) : slot_(enter_temporary(path)) {}

void SignalTemporary::leave() {
    leave_temporary(slot_);
    slot_ = -1;
}

void remove_temporaries_for_signal() noexcept {
    for (TempSlot& slot : g_temporaries) {
        const std::uint64_t word = slot.word.load(std::memory_order_acquire);
        if ((word & 3) != kLive) continue;
        char path[sizeof slot.path];
        std::size_t n = 0;
        for (; n + 1 < sizeof path && slot.path[n] != '\0'; ++n) path[n] = slot.path[n];
        path[n] = '\0';
        std::atomic_thread_fence(std::memory_order_acquire);
        if (slot.word.load(std::memory_order_relaxed) != word) continue; // reused meanwhile
        ::unlink(path);
    }
}

void AtomicFile::check() {
    if (!out_) throw std::runtime_error("writing " + temp_ + " failed: " + std::strerror(errno));
}

void AtomicFile::commit() {
    out_.flush();
    out_.close();
    if (!out_) throw std::runtime_error("writing " + temp_ + " failed");
    if (std::rename(temp_.c_str(), path_.c_str()) != 0)
        throw std::runtime_error("cannot rename " + temp_ + " to " + path_ + ": " + std::strerror(errno));
    committed_ = true;
    removed_on_signal_.leave(); // after the rename: a signal between the two unlinks no file
}

} // namespace vbx
