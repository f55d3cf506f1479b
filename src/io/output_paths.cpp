#include "output_paths.h"

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <fmt/format.h>

#include <verletbox/errors.h>

namespace vbx {

namespace {

namespace fs = std::filesystem;

/// What a path names now: the file it reaches (through symlinks) by device and inode when it
/// exists, and its absolute, normalised form either way (for paths not yet made).
struct Identity {
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
    fs::path resolved;
};

Identity identify(const std::string& path) {
    Identity id;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        id.exists = true;
        id.dev = st.st_dev;
        id.ino = st.st_ino;
    }
    std::error_code ec;
    id.resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) id.resolved = fs::absolute(path).lexically_normal();
    return id;
}

bool same(const Identity& a, const Identity& b) {
    if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
    return a.resolved == b.resolved;
}

std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    return "not a regular file";
}

[[noreturn]] void refuse(const std::string& what, const std::string& path, const std::string& why) {
    throw UsageError(fmt::format("{} {}: {}", what, path, why));
}

// A file target that exists must be a regular file, reached directly or through a symlink.
void check_file_target(const std::string& what, const std::string& path) {
    struct stat link {};
    if (::lstat(path.c_str(), &link) != 0) return; // not there yet: it will be made
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) refuse(what, path, "is a symlink to a missing file; refusing to write");
    if (!S_ISREG(st.st_mode))
        refuse(what, path, "is " + kind_of(st.st_mode) + ", not a regular file; refusing to write");
}

// The folder a file goes into: made if missing, refused if something else stands there.
fs::path parent_of(const std::string& path) {
    const fs::path p = fs::path(path).parent_path();
    return p.empty() ? fs::path(".") : p;
}

void make_folder(const std::string& what, const fs::path& dir) {
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return;
    if (fs::exists(dir, ec)) refuse(what, dir.string(), "is not a folder");
    fs::create_directories(dir, ec);
    if (ec) refuse(what, dir.string(), "cannot make the folder: " + ec.message());
}

} // namespace

void OutputPaths::input(const std::string& path, const std::string& what) { inputs_.push_back({path, what}); }
void OutputPaths::file(const std::string& path, const std::string& what) {
    if (!path.empty()) files_.push_back({path, what});
}
void OutputPaths::folder(const std::string& path, const std::string& what) {
    if (!path.empty()) folders_.push_back({path, what});
}

void OutputPaths::check() const {
    std::vector<Identity> in, out;
    for (const Entry& e : inputs_) in.push_back(identify(e.path));
    std::vector<const Entry*> outputs;
    for (const Entry& e : files_) outputs.push_back(&e);
    for (const Entry& e : folders_) outputs.push_back(&e);
    for (const Entry* e : outputs) out.push_back(identify(e->path));

    for (std::size_t k = 0; k < outputs.size(); ++k) {
        const Entry& o = *outputs[k];
        for (std::size_t i = 0; i < inputs_.size(); ++i)
            if (same(out[k], in[i]))
                refuse(o.what, o.path,
                       fmt::format("is the {} {}; refusing to overwrite an input", inputs_[i].what, inputs_[i].path));
        for (std::size_t j = 0; j < k; ++j)
            if (same(out[k], out[j]))
                refuse(o.what, o.path, fmt::format("is also given as {} {}", outputs[j]->what, outputs[j]->path));
    }
    for (const Entry& f : files_) check_file_target(f.what, f.path);
    for (const Entry& d : folders_) {
        struct stat st {};
        if (::stat(d.path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) refuse(d.what, d.path, "is not a folder");
    }
}

void OutputPaths::make_folders() const {
    for (const Entry& f : files_) {
        make_folder(f.what, parent_of(f.path));
        remove_stale_temps(parent_of(f.path).string(), fs::path(f.path).filename().string() + ".tmp.");
    }
    for (const Entry& d : folders_) make_folder(d.what, d.path);
}

int remove_stale_temps(const std::string& dir, const std::string& prefix) {
    int removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const std::size_t tmp = name.rfind(".tmp.");
        if (tmp == std::string::npos || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(tmp + 5);
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const auto pid = static_cast<pid_t>(std::stol(digits));
        // kill(pid, 0) fails with ESRCH only when no such process exists: its temp is stale.
        if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
        std::error_code rm;
        if (fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

} // namespace vbx
