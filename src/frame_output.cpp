#include "frame_output.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "png_io.h"

namespace vbx {

FrameWriter::FrameWriter(std::string dir, int width, int height, unsigned workers)
    : dir_(std::move(dir)), width_(width), height_(height), capacity_(2 * std::max(1u, workers)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
    for (unsigned i = 0; i < std::max(1u, workers); ++i) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
    }
    not_empty_.notify_all();
    for (auto& t : workers_) t.join();
}

std::string FrameWriter::frame_name(std::int64_t index) { return fmt::format("frame_{:06d}.png", index); }

void FrameWriter::submit(std::int64_t index, std::vector<std::uint8_t> rgba) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back({index, std::move(rgba)});
    not_empty_.notify_one();
}

void FrameWriter::finish() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return (queue_.empty() && busy_ == 0) || error_; });
    if (error_) std::rethrow_exception(error_);
}

double FrameWriter::encode_seconds() const {
    std::lock_guard lock(mutex_);
    return encode_seconds_;
}

void FrameWriter::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        not_empty_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return; // closing, nothing left
        Job job = std::move(queue_.front());
        queue_.pop_front();
        ++busy_;
        not_full_.notify_one();
        lock.unlock();
        const auto start = std::chrono::steady_clock::now();
        std::exception_ptr failed;
        try {
            write_file_atomic(dir_ + "/" + frame_name(job.index), encode_png(job.rgba.data(), width_, height_));
        } catch (...) {
            failed = std::current_exception();
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        lock.lock();
        encode_seconds_ += seconds;
        if (failed && !error_) error_ = failed;
        --busy_;
        if (queue_.empty() && busy_ == 0) idle_.notify_all();
        if (error_) {
            not_full_.notify_all();
            idle_.notify_all();
        }
    }
}

bool VideoPipe::available() {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string dirs(path);
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t end = dirs.find(':', start);
        const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!dir.empty() && ::access((dir + "/ffmpeg").c_str(), X_OK) == 0) return true;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return false;
}

VideoPipe::VideoPipe(const std::string& path, int width, int height, double fps) : path_(path) {
    if (!available()) throw std::runtime_error("--video needs ffmpeg on PATH (Debian: apt-get install ffmpeg)");
    // Even dimensions for yuv420p; frames arrive top row first, as ffmpeg expects.
    const std::string cmd = fmt::format(
        "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s {}x{} -r {} -i - -c:v libx264 -pix_fmt yuv420p "
        "-vf \"pad=ceil(iw/2)*2:ceil(ih/2)*2\" '{}'",
        width, height, fps, path);
    pipe_ = ::popen(cmd.c_str(), "w");
    if (!pipe_) throw std::runtime_error("cannot start ffmpeg");
}

VideoPipe::~VideoPipe() {
    if (pipe_) ::pclose(pipe_);
}

void VideoPipe::write(const std::vector<std::uint8_t>& rgba) {
    if (std::fwrite(rgba.data(), 1, rgba.size(), pipe_) != rgba.size())
        throw std::runtime_error("ffmpeg stopped reading frames for " + path_);
}

void VideoPipe::finish() {
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("ffmpeg failed writing " + path_);
}

} // namespace vbx
