#pragma once
// A file that appears whole or not at all: written under a temporary name in the same folder,
// renamed over the target on commit(), removed if never committed. A symlink is written
// through (its target is replaced, the link kept).
#include <fstream>
#include <string>

namespace vbx {

/// A temporary file that a signal ending the process removes (remove_temporaries_for_signal)
/// while this lives: made known before the file is made, forgotten once it is renamed into
/// place or removed (leave(), or the destructor).
class SignalTemporary {
public:
    explicit SignalTemporary(const std::string& path);
    ~SignalTemporary() { leave(); }
    SignalTemporary(const SignalTemporary&) = delete;
    SignalTemporary& operator=(const SignalTemporary&) = delete;
    void leave();

private:
    int slot_ = -1; // its place among the temporaries a signal removes (-1: none was free)
};

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ofstream& stream() { return out_; }
    /// Throws std::runtime_error if a write has failed so far (a full disk shows here as soon
    /// as the stream's buffer is flushed, not only at commit).
    void check();
    /// Flush, close and rename into place; throws std::runtime_error on any I/O failure.
    void commit();

private:
    std::string path_, temp_;
    SignalTemporary removed_on_signal_; // before out_: known before the file exists
    std::ofstream out_;
    bool committed_ = false;
};

/// Removes every SignalTemporary's file (each AtomicFile's not yet committed or removed), for
/// a signal handler about to end the process (Ctrl-C, SIGTERM): async-signal-safe (lock-free
/// atomics and unlink only). Up to kSignalTemporaries files at a time are known to it; one made
/// while all are taken is still removed by its owner, not by this.
void remove_temporaries_for_signal() noexcept;
inline constexpr int kSignalTemporaries = 256;

} // namespace vbx
