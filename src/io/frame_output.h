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

#include "atomic_file.h" // SignalTemporary

namespace vbx {

/// DIR/frame_000000.png, … each encoded on a worker and written atomically (temporary name,
/// then rename). submit() blocks while `2 × workers` frames wait, which bounds the memory.
/// The first frame that fails to write stops the writer: frames queued after it are dropped
/// and any later frame another worker finished is removed, so the folder never has a gap.
/// On construction the folder is made, a probe file proves it writable, and stale temporary
/// frames of killed runs are removed.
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
    /// How many frame_*.png files `dir` holds (0 when it does not exist).
    static std::int64_t count_frames(const std::string& dir);
    /// Remove every frame_*.png in `dir`.
    static void remove_frames(const std::string& dir);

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
    std::int64_t failed_index_ = -1;    // the first frame that could not be written
    std::vector<std::int64_t> written_; // frames on disk, for removing those past a failure
    void remove_frames_after_failure();
    double encode_seconds_ = 0.0;
};

/// Raw RGBA frames piped to `ffmpeg`, in order, encoded as H.264. ffmpeg is started with an
/// argument vector (no shell), writes to a temporary name that is renamed over `path` only
/// when it succeeds, and its stderr is kept for the message when it fails. A dead ffmpeg is
/// an error (std::runtime_error), never a SIGPIPE.
class VideoPipe {
public:
    VideoPipe(const std::string& path, int width, int height, double fps);
    ~VideoPipe();
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;
    void write(const std::vector<std::uint8_t>& rgba);
    /// Close the pipe, wait for ffmpeg and move the video into place.
    void finish();
    /// True when an `ffmpeg` executable is on PATH.
    static bool available();
    /// ffmpeg's container name for the file's extension (".mp4" → "mp4", ".mkv" → "matroska",
    /// ".mov" → "mov"); empty when the extension is not one of these.
    static std::string container_for(const std::string& path);

private:
    void stop_child();
    std::string failure(const std::string& what);

    std::string path_, temp_;
    SignalTemporary removed_on_signal_; // ffmpeg's output until it is renamed into place
    int fd_ = -1;                       // ffmpeg's stdin
    int pid_ = -1;                      // ffmpeg
    std::thread stderr_reader_;
    std::string stderr_;        // what ffmpeg said (the last 4 KiB)
    std::string stderr_status_; // how ffmpeg ended when it failed; empty on success
};
} // namespace vbx
