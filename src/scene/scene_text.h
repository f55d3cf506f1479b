#pragma once
// The scene file's text, bounded before the TOML parser sees it (docs/safety.md): a regular
// file of at most kMaxSceneBytes, nesting at most kMaxTomlDepth deep, and no non-ASCII
// character outside strings and comments.
#include <cstddef>
#include <string>
#include <string_view>

namespace vbx {

/// Largest scene file read, bytes. The largest shipped scene is under 2 KB; a scene lists
/// blocks of particles, not particles, so 16 MiB is far past any hand-written one.
inline constexpr std::size_t kMaxSceneBytes = 16u << 20;
/// Deepest nesting of dotted keys, table headers, arrays and inline tables. toml++ 3.3 parses
/// these by recursion and overflows the stack somewhere past 10,000 levels; scenes need 3.
inline constexpr int kMaxTomlDepth = 64;

/// The whole file, refused (SceneError, "(file)") when it is not a regular file or too large.
std::string read_scene_text(const std::string& path);

/// Refuse (SceneError with line and column) text nested deeper than kMaxTomlDepth, or holding
/// a non-ASCII byte where toml++ 3.3 passes it to is_whitespace(), whose non-ASCII branch
/// reaches __builtin_unreachable for most code points (é, ö, ² …): outside strings and comments
/// (TOML allows none there), in a quoted key (no scene key has one), and right after a
/// backslash in a basic string (an escape, or the next line after a line-ending backslash;
/// write \uXXXX there). Non-ASCII text elsewhere in string values and in comments is allowed.
void guard_toml_text(std::string_view text, const std::string& name);

} // namespace vbx
