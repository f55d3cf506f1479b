// Where and how a report was made: read off the machine, the compiler and the source tree.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "process.h"
#include "report.h"

#ifndef VERLETBOX_CXX_FLAGS
#define VERLETBOX_CXX_FLAGS "unknown"
#endif
#ifndef VERLETBOX_SOURCE_DIR
#define VERLETBOX_SOURCE_DIR "."
#endif

namespace vbx {

namespace {

std::string first_value(const std::string& path, const std::string& key) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(key, 0) == 0) {
            std::string v = line.substr(line.find_first_of(":=") + 1);
            v.erase(0, v.find_first_not_of(" \t\""));
            while (!v.empty() && (v.back() == '"' || v.back() == ' ')) v.pop_back();
            return v;
        }
    return "unknown";
}

std::string git_describe() {
    const ProcessResult git = run_program(
        {"git", "-C", VERLETBOX_SOURCE_DIR, "describe", "--always", "--dirty", "--abbrev=12"}, "", "", true);
    std::string out = git.exit_code == 0 ? git.output : std::string();
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out.empty() ? "unknown (not a git checkout)" : out;
}

} // namespace

BuildStamp build_stamp() {
    BuildStamp s;
    s.machine = fmt::format("{}, {} hardware threads", first_value("/proc/cpuinfo", "model name"),
                            std::thread::hardware_concurrency());
    s.os = first_value("/etc/os-release", "PRETTY_NAME");
#if defined(__clang__)
    s.compiler = fmt::format("clang {}", __clang_version__);
#elif defined(__GNUC__)
    s.compiler = fmt::format("g++ {}", __VERSION__);
#else
    s.compiler = "unknown";
#endif
    s.flags = VERLETBOX_CXX_FLAGS;
    s.commit = git_describe();
    s.date = fmt::format("{:%Y-%m-%d %H:%M} UTC",
                         fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
    return s;
}

} // namespace vbx
