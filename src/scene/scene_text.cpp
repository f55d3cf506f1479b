#include "scene_text.h"

#include <cerrno>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <verletbox/errors.h>

namespace vbx {

std::string read_scene_text(const std::string& path) {
    auto fail = [&](const std::string& why) { throw SceneError(path, 0, 0, "(file)", why); };
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) fail(std::string("cannot open the scene file: ") + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) fail("is not a regular file");
    if (static_cast<std::size_t>(st.st_size) > kMaxSceneBytes)
        fail(fmt::format("is {} bytes; a scene file may hold at most {} bytes", st.st_size, kMaxSceneBytes));
    std::string text;
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(std::string("cannot read the scene file: ") + std::strerror(errno));
        if (n == 0) break;
        text.append(buf, static_cast<std::size_t>(n));
        if (text.size() > kMaxSceneBytes) fail(fmt::format("holds more than {} bytes", kMaxSceneBytes)); // grew
    }
    return text;
}

void guard_toml_text(std::string_view text, const std::string& name) {
    // A small scanner of TOML's structure: it skips strings and comments, and counts what the
    // parser would recurse on: key components (dotted keys, table headers) and open brackets.
    enum class Context { key, header, value };
    Context ctx = Context::key;
    std::vector<char> open;  // '[' and '{' of the value being read
    bool inline_key = false; // inside '{', before the '=' of an entry
    int components = 0;      // dots in the key being read
    bool line_blank = true;  // nothing but blanks so far on this line
    bool in_bare = false;    // inside a bare value token (a number, date, boolean …)
    int line = 1;
    std::size_t line_start = 0;
    const std::size_t n = text.size();
    auto fail = [&](std::size_t at, const std::string& why) {
        throw SceneError(name, line, static_cast<int>(at - line_start + 1), "(syntax)", why);
    };
    auto too_deep = [&](std::size_t at) {
        if (components + static_cast<int>(open.size()) > kMaxTomlDepth)
            fail(at, fmt::format("nested more than {} levels deep (keys, tables, arrays)", kMaxTomlDepth));
    };
    auto new_line = [&](std::size_t at) {
        ++line;
        line_start = at + 1;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const char c = text[i];
        if (static_cast<unsigned char>(c) >= 0x80) fail(i, "a non-ASCII character outside a string or comment");
        if (c == '#') { // a comment runs to the end of the line (any bytes)
            const std::size_t end = text.find('\n', i);
            if (end == std::string_view::npos) break;
            i = end - 1;
            continue;
        }
        // A quote opens a string, and a bracket an array or table, only where a key or a value
        // starts; inside a bare value (`0'x`, `2500-00-['…`) they are stray characters that
        // toml++ reads as part of the token, testing each with is_whitespace(), as the
        // non-ASCII check here then does.
        const bool in_value = ctx == Context::value && !inline_key;
        const char before = i > 0 ? text[i - 1] : '\n';
        const bool token_start =
            in_value ? !in_bare : std::string_view(" \t\r\n=[{,.").find(before) != std::string_view::npos;
        if ((c == '"' || c == '\'') && token_start) { // a string: skipped whole, escapes and line breaks included
            const bool triple = text.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
            // toml++ 3.3 tests the characters of a quoted key, and the one after a backslash
            // (past a line-ending backslash's blanks), with is_whitespace(), which reaches
            // __builtin_unreachable for most non-ASCII code points (found by fuzz_scene).
            const bool key = ctx != Context::value || inline_key;
            std::size_t k = i + (triple ? 3 : 1);
            for (; k < n; ++k) {
                if (key && static_cast<unsigned char>(text[k]) >= 0x80)
                    fail(k, "a non-ASCII character in a quoted key");
                if (text[k] == '\\' && c == '"') {
                    std::size_t next = k + 1;
                    while (triple && next < n && std::string_view(" \t\r\n").find(text[next]) != std::string_view::npos)
                        ++next;
                    if (next < n && static_cast<unsigned char>(text[next]) >= 0x80) {
                        for (std::size_t p = k + 1; p < next; ++p)
                            if (text[p] == '\n') new_line(p);
                        fail(next, "a non-ASCII character right after a backslash (write it as \\uXXXX)");
                    }
                    if (k + 1 < n && text[k + 1] == '\n') new_line(k + 1);
                    ++k;
                } else if (text[k] == '\n') {
                    if (!triple) break; // unterminated: the parser says so
                    new_line(k);
                } else if (text[k] == c && (!triple || text.substr(k, 3) == text.substr(i, 3))) {
                    if (triple) k += 2;
                    break;
                }
            }
            i = (k < n && text[k] == '\n') ? k - 1 : k;
            line_blank = false;
            in_bare = in_value; // whatever follows a string value directly belongs to its token
            continue;
        }
        if (c == '\n') {
            new_line(i);
            line_blank = true;
            in_bare = false;
            if (open.empty()) { // a statement ends with its line unless a bracket is open
                ctx = Context::key;
                components = 0;
            }
            continue;
        }
        const bool blank = c == ' ' || c == '\t' || c == '\r';
        switch (ctx) {
        case Context::key:
            if (c == '[' && line_blank) ctx = Context::header;
            if (c == '.') ++components, too_deep(i);
            if (c == '=') ctx = Context::value, components = 0;
            break;
        case Context::header:
            if (c == '.') ++components, too_deep(i);
            break;
        case Context::value:
            if (inline_key && c == '.') ++components, too_deep(i);
            if (inline_key && c == '=') inline_key = false, components = 0;
            if (in_value && in_bare && c != ']' && c != '}' && c != ',' && !blank) break; // the token goes on
            in_bare = in_value && !blank && c != '[' && c != '{' && c != ']' && c != '}' && c != ',' && c != '=';
            if (c == '[' || c == '{') {
                open.push_back(c);
                inline_key = c == '{';
                components = 0;
                too_deep(i);
            } else if ((c == ']' || c == '}') && !open.empty()) {
                open.pop_back();
                inline_key = false;
            } else if (c == ',' && !open.empty() && open.back() == '{') {
                inline_key = true;
                components = 0;
            }
            break;
        }
        if (!blank) line_blank = false;
    }
}

} // namespace vbx
