#pragma once
// Every path a command reads and writes, checked together before any work starts (README
// "Safety"): an output is never an input or another output, never a device, FIFO, socket or
// folder where a file is expected, and its parent folders exist or are made. A refusal is a
// UsageError naming both paths (exit 2); nothing has been written when it is thrown.
#include <string>
#include <vector>

namespace vbx {

class OutputPaths {
public:
    /// A file the command reads: no output may be it.
    void input(const std::string& path, const std::string& what);
    /// A file written whole (temporary name, then rename). A symlink is written through to
    /// its target, which must be a regular file.
    void file(const std::string& path, const std::string& what);
    /// A folder the command writes files into (made if missing).
    void folder(const std::string& path, const std::string& what);

    /// Refuse what must not be written (UsageError); changes nothing on disk.
    void check() const;
    /// Make the folders the outputs need (UsageError when one cannot be made).
    void make_folders() const;
    /// check(), then make_folders().
    void prepare() const {
        check();
        make_folders();
    }

private:
    struct Entry {
        std::string path, what;
    };
    std::vector<Entry> inputs_, files_, folders_;
};

/// Remove this tool's temporary files `<name>.tmp.<pid>` in `dir` whose process is gone and
/// whose name starts with `prefix` (left by a killed run). Returns how many were removed.
int remove_stale_temps(const std::string& dir, const std::string& prefix);

} // namespace vbx
