#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

namespace vbx {

namespace {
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
    : path_(through_links(std::move(path))), temp_(path_ + ".tmp." + std::to_string(::getpid())) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + temp_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::remove(temp_.c_str());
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
}

} // namespace vbx
