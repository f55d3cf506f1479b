#pragma once
// Starting another program without a shell (docs/safety.md): an argument vector, searched on
// PATH, so no file name is ever read as shell syntax.
#include <string>
#include <vector>

namespace vbx {

struct ProcessResult {
    int exit_code = -1; // the program's exit status; -1 when it could not be started; 128 + n if killed by signal n
    std::string output; // its standard output, when captured (at most 64 KiB)
};

/// Run argv[0] (found on PATH) with `argv`, in folder `cwd` (empty: this one), standard input
/// from /dev/null, standard error to `stderr_path` (empty: discarded), standard output captured
/// when `capture_output`, else discarded. Waits for it to end.
ProcessResult run_program(const std::vector<std::string>& argv, const std::string& cwd = "",
                          const std::string& stderr_path = "", bool capture_output = false);

} // namespace vbx
