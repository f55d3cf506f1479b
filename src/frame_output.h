#pragma once
// Where rendered frames go: PNG files written by worker threads (encoding overlaps simulation
// and rendering), or raw frames piped to ffmpeg for a video.
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace vbx {

/// DIR/frame_000000.png, … each encoded on a worker and written atomically (temporary name,
/// then rename). submit() blocks while `2 × workers` frames wait, which bounds the memory.
class FrameWriter {
public:
    FrameWriter(std::string dir, int width, int height, unsigned workers);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    void submit(std::int64_t index, std::vector<std::uint8_t> rgba);
    /// Wait until every submitted frame is on disk; rethrows the first worker error.
    void finish();
    /// Seconds the workers spent encoding and writing, summed over workers.
    double encode_seconds() const;
    static std::string frame_name(std::int64_t index);

private:
    struct Job {
        std::int64_t index;
        std::vector<std::uint8_t> rgba;
    };
    void work();

    std::string dir_;
    int width_, height_;
    std::size_t capacity_;
    std::vector<std::thread> workers_;
    mutable std::mutex mutex_;
    std::condition_variable not_empty_, not_full_, idle_;
    std::deque<Job> queue_;
    std::size_t busy_ = 0;
    bool closing_ = false;
    std::exception_ptr error_;
    double encode_seconds_ = 0.0;
};

/// Raw RGBA frames piped to `ffmpeg`, in order, encoded as H.264 in an MP4.
class VideoPipe {
public:
    VideoPipe(const std::string& path, int width, int height, double fps);
    ~VideoPipe();
    void write(const std::vector<std::uint8_t>& rgba);
    /// Close the pipe and check that ffmpeg succeeded.
    void finish();
    /// True when an `ffmpeg` executable is on PATH.
    static bool available();

private:
    std::FILE* pipe_ = nullptr;
    std::string path_;
};

} // namespace vbx
