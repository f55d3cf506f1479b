#pragma once
// Running the verletbox executable as a user does, for the command-line tests: exit code and
// output, with extra environment, or with its peak memory and wall time measured.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace vbx::test {

namespace fs = std::filesystem;

struct Result {
    int code;
    std::string out; // stdout and stderr together
};

/// A shell command line of the test's own making (never a user's), its output captured.
inline Result run_command(const std::string& cmd) {
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result run(const std::string& args) { return run_command(std::string(VERLETBOX_EXE) + " " + args + " 2>&1"); }

/// The command with extra environment, e.g. "PATH=/nonexistent" (the executable's path is absolute).
inline Result run_with_env(const std::string& env, const std::string& args) {
    return run_command("env " + env + " " + std::string(VERLETBOX_EXE) + " " + args + " 2>&1");
}

/// verletbox with exactly these arguments (no shell) and `env` (NAME=VALUE) added to the
/// environment, in folder `cwd` (empty: this one); stdout and stderr together.
inline Result run_args(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
                       const std::string& cwd = "") {
    std::vector<std::string> all{VERLETBOX_EXE};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv, envp;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> environment(env);
    for (char** e = environ; *e; ++e) environment.emplace_back(*e); // the first PATH= wins
    for (std::string& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    int out[2];
    if (pipe(out) != 0) return {-1, "pipe failed"};
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_adddup2(&files, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&files, out[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&files, out[0]);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&files, cwd.c_str());
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&files);
    close(out[1]);
    std::string text;
    char buf[4096];
    for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
    close(out[0]);
    if (rc != 0) return {-1, "spawn failed"};
    int status = 0;
    waitpid(pid, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

struct Measured {
    int code = -1;
    long max_rss_kb = 0; // peak resident memory of the process
    double seconds = 0.0;
};

/// verletbox with exactly these arguments (no shell), output discarded; its exit code, peak
/// memory (wait4's rusage) and wall time.
inline Measured run_measured(const std::vector<std::string>& args) {
    std::vector<std::string> all{VERLETBOX_EXE};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = -1;
    Measured m;
    if (posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ) != 0) return m;
    posix_spawn_file_actions_destroy(&files);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    m.max_rss_kb = usage.ru_maxrss;
    return m;
}

inline std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A fresh folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("verletbox_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::size_t files_in_dir() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}));
    }
    fs::path dir_;
};

} // namespace vbx::test
