#include "process.h"

#include <cerrno>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace vbx {

ProcessResult run_program(const std::vector<std::string>& argv, const std::string& cwd, const std::string& stderr_path,
                          bool capture_output) {
    ProcessResult r;
    if (argv.empty()) return r;
    std::vector<std::string> args = argv;
    std::vector<char*> ptrs;
    for (std::string& a : args) ptrs.push_back(a.data());
    ptrs.push_back(nullptr);
    int out[2] = {-1, -1};
    if (capture_output && ::pipe2(out, O_CLOEXEC) != 0) return r;
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (capture_output)
        posix_spawn_file_actions_adddup2(&files, out[1], STDOUT_FILENO);
    else
        posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, STDERR_FILENO, stderr_path.empty() ? "/dev/null" : stderr_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&files, cwd.c_str());
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, ptrs[0], &files, nullptr, ptrs.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (capture_output) ::close(out[1]);
    if (rc == 0 && capture_output) {
        char buf[4096];
        for (;;) {
            const ssize_t n = ::read(out[0], buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            if (r.output.size() < (64u << 10)) r.output.append(buf, static_cast<std::size_t>(n));
        }
    }
    if (capture_output) ::close(out[0]);
    if (rc != 0) return r;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    return r;
}

} // namespace vbx
