#pragma once
// The ways a command refuses to go on: a scene that is wrong, a request that is wrong (flags,
// paths, inputs past their limits), and a state that went bad.
#include <stdexcept>
#include <string>

namespace vbx {

/// A scene file problem, located: "file:line:col: key: what is wrong". Exit code 2.
class SceneError : public std::runtime_error {
public:
    SceneError(const std::string& file, int line, int column, const std::string& key, const std::string& what)
        : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key + ": " +
                             what),
          file_(file), key_(key), reason_(what), line_(line), column_(column) {}
    const std::string& file() const { return file_; }
    const std::string& key() const { return key_; }
    const std::string& reason() const { return reason_; } // the message without its location
    int line() const { return line_; }
    int column() const { return column_; }

private:
    std::string file_, key_, reason_;
    int line_, column_;
};

/// A request refused before any work: a flag out of range, an output that would overwrite an
/// input or another output, an input past its size limit. Exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The simulation produced a non-finite value (step and particle named). Exit code 3.
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace vbx
