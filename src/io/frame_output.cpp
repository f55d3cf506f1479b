#include "frame_output.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "atomic_file.h"
#include "output_paths.h"
#include "png_io.h"

extern char** environ;

namespace vbx {

FrameWriter::FrameWriter(std::string dir, int width, int height, unsigned workers)
    : dir_(std::move(dir)), width_(width), height_(height), capacity_(2 * std::max(1u, workers)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
    remove_stale_temps(dir_, "frame_");
    // Fail now, not after the first frame's simulation, if the folder cannot take files.
    { AtomicFile probe(dir_ + "/.verletbox_probe"); }
    for (unsigned i = 0; i < std::max(1u, workers); ++i) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
    }
    not_empty_.notify_all();
    for (auto& t : workers_) t.join();
    if (error_) remove_frames_after_failure();
}

std::string FrameWriter::frame_name(std::int64_t index) { return fmt::format("frame_{:06d}.png", index); }

namespace {
bool is_frame_file(const std::filesystem::directory_entry& e) {
    std::error_code ec;
    if (!e.is_regular_file(ec)) return false;
    const std::string name = e.path().filename().string();
    return name.size() > 10 && name.compare(0, 6, "frame_") == 0 && name.compare(name.size() - 4, 4, ".png") == 0;
}
} // namespace

std::int64_t FrameWriter::count_frames(const std::string& dir) {
    std::int64_t n = 0;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        n += is_frame_file(*it);
    return n;
}

void FrameWriter::remove_frames(const std::string& dir) {
    std::error_code ec;
    std::vector<std::filesystem::path> frames;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (is_frame_file(*it)) frames.push_back(it->path());
    for (const auto& f : frames)
        if (!std::filesystem::remove(f, ec) && ec)
            throw std::runtime_error("cannot remove " + f.string() + ": " + ec.message());
}

void FrameWriter::submit(std::int64_t index, std::vector<std::uint8_t> rgba) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back({index, std::move(rgba)});
    not_empty_.notify_one();
}

void FrameWriter::finish() {
    std::unique_lock lock(mutex_);
    // After a failure the workers drop what is queued, so this ends either way.
    idle_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
    if (error_) {
        remove_frames_after_failure();
        std::rethrow_exception(error_);
    }
}

void FrameWriter::remove_frames_after_failure() {
    for (std::int64_t index : written_)
        if (index > failed_index_) std::remove((dir_ + "/" + frame_name(index)).c_str());
    written_.clear();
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
        not_full_.notify_one();
        if (error_) { // a frame failed: the frames after it are not written
            if (queue_.empty() && busy_ == 0) idle_.notify_all();
            continue;
        }
        ++busy_;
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
        if (failed) {
            if (!error_) error_ = failed;
            failed_index_ = failed_index_ < 0 ? job.index : std::min(failed_index_, job.index);
            not_full_.notify_all();
        } else {
            written_.push_back(job.index);
        }
        --busy_;
        if (queue_.empty() && busy_ == 0) idle_.notify_all();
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

std::string VideoPipe::container_for(const std::string& path) {
    static constexpr std::pair<std::string_view, std::string_view> kContainers[] = {
        {".mp4", "mp4"}, {".mkv", "matroska"}, {".mov", "mov"}};
    const std::string ext = std::filesystem::path(path).extension().string();
    for (const auto& [e, name] : kContainers)
        if (ext == e) return std::string(name);
    return {};
}

VideoPipe::VideoPipe(const std::string& path, int width, int height, double fps)
    : path_(path), temp_(path + ".tmp." + std::to_string(::getpid())), removed_on_signal_(temp_) {
    const std::string container = container_for(path);
    if (container.empty()) throw std::runtime_error("--video " + path + ": the file must end in .mp4, .mkv or .mov");
    if (!available()) throw std::runtime_error("--video needs ffmpeg on PATH (Debian: apt-get install ffmpeg)");
    // Even dimensions for yuv420p; frames arrive top row first, as ffmpeg expects.
    const std::vector<std::string> args = {"ffmpeg",   "-loglevel",
                                           "error",    "-y",
                                           "-f",       "rawvideo",
                                           "-pix_fmt", "rgba",
                                           "-s",       fmt::format("{}x{}", width, height),
                                           "-r",       fmt::format("{}", fps),
                                           "-i",       "-",
                                           "-c:v",     "libx264",
                                           "-pix_fmt", "yuv420p",
                                           "-vf",      "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                           "-f",       container,
                                           temp_};
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    int in[2], err[2];
    if (::pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe for ffmpeg");
    if (::pipe2(err, O_CLOEXEC) != 0) {
        ::close(in[0]);
        ::close(in[1]);
        throw std::runtime_error("cannot make a pipe for ffmpeg");
    }
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_adddup2(&files, in[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&files, err[1], STDERR_FILENO);
    // Its own process group, so a Ctrl-C meant for verletbox (which finishes the frame in hand
    // and then closes the video) does not kill ffmpeg half-way; default signals, empty mask.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, "ffmpeg", &files, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attr);
    ::close(in[0]);
    ::close(err[1]);
    if (rc != 0) {
        ::close(in[1]);
        ::close(err[0]);
        throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(rc));
    }
    pid_ = pid;
    fd_ = in[1];
    stderr_reader_ = std::thread([this, fd = err[0]] {
        char buf[4096];
        for (;;) {
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            stderr_.append(buf, static_cast<std::size_t>(n));
            if (stderr_.size() > 8192) stderr_.erase(0, stderr_.size() - 4096);
        }
        ::close(fd);
    });
}

// Close ffmpeg's input and wait for it; the exit status as text ("" for success).
void VideoPipe::stop_child() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (pid_ > 0) {
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
        if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
            stderr_status_ = fmt::format("ffmpeg exited with status {}", WEXITSTATUS(status));
        else if (WIFSIGNALED(status))
            stderr_status_ = fmt::format("ffmpeg was killed by signal {}", WTERMSIG(status));
    }
    if (stderr_reader_.joinable()) stderr_reader_.join();
}

std::string VideoPipe::failure(const std::string& what) {
    stop_child();
    std::remove(temp_.c_str());
    std::string said = stderr_;
    while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
    std::string msg = fmt::format("{} {}", what, path_);
    if (!stderr_status_.empty()) msg += " (" + stderr_status_ + ")";
    if (!said.empty()) msg += "; ffmpeg said: " + said;
    return msg + "; no video written";
}

VideoPipe::~VideoPipe() {
    if (pid_ > 0) ::kill(pid_, SIGTERM); // unfinished: the run failed or was abandoned
    stop_child();
    std::remove(temp_.c_str());
}

void VideoPipe::write(const std::vector<std::uint8_t>& rgba) {
    // SIGPIPE held back in this thread: a dead ffmpeg makes write() fail with EPIPE instead of
    // ending verletbox; the pending signal is then taken so it is never delivered.
    sigset_t pipe_signal, old;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal, &old);
    std::size_t done = 0;
    int error = 0;
    while (done < rgba.size()) {
        const ssize_t n = ::write(fd_, rgba.data() + done, rgba.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = errno;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    if (error == EPIPE) {
        const timespec zero{0, 0};
        while (sigtimedwait(&pipe_signal, nullptr, &zero) > 0) {
        }
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (error) throw std::runtime_error(failure("ffmpeg stopped reading frames for"));
}

void VideoPipe::finish() {
    stop_child();
    if (!stderr_status_.empty()) throw std::runtime_error(failure("ffmpeg failed writing"));
    if (std::rename(temp_.c_str(), path_.c_str()) != 0)
        throw std::runtime_error(
            failure(std::string("cannot rename ffmpeg's output (") + std::strerror(errno) + ") to"));
    removed_on_signal_.leave();
}

} // namespace vbx
