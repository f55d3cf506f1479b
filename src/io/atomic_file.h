#pragma once
// A file that appears whole or not at all: written under a temporary name in the same folder,
// renamed over the target on commit(), removed if never committed. A symlink is written
// through (its target is replaced, the link kept).
#include <fstream>
#include <string>

namespace vbx {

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
    std::ofstream out_;
    bool committed_ = false;
};

} // namespace vbx
