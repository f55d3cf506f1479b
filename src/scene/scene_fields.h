#pragma once
// Typed, located reads from one TOML table. Every read marks its key as used; finish() refuses
// whatever was left, so a misspelt key is an error rather than a silent default.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include <verletbox/names.h>
#include <verletbox/vec2.h>

namespace vbx {

/// Accepted interval for a number; bounds are inclusive unless marked open.
struct Range {
    double min = -1e300, max = 1e300;
    bool min_open = false;
};
inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, 1e300, true};
inline constexpr Range kNonNegative{0.0, 1e300, false};

class Fields {
public:
    Fields(const toml::table& table, std::string path, std::string file);

    bool has(std::string_view key) const;
    double number(std::string_view key, std::optional<double> fallback, Range range = kAny);
    std::optional<double> optional_number(std::string_view key, Range range = kAny);
    std::int64_t integer(std::string_view key, std::optional<std::int64_t> fallback, std::int64_t min,
                         std::int64_t max);
    Vec2 vec2(std::string_view key, std::optional<Vec2> fallback, Range range = kAny);
    /// A 2-element integer array, e.g. grid counts.
    std::pair<std::int64_t, std::int64_t> int_pair(std::string_view key, std::int64_t min, std::int64_t max);
    std::string string(std::string_view key, std::optional<std::string> fallback);
    /// A string that must be one of `choices`.
    std::string choice(std::string_view key, std::optional<std::string> fallback,
                       const std::vector<std::string_view>& choices);
    /// An enum value by its name in the enum's table (verletbox/names.h).
    template <class E>
    E choice_of(std::string_view key, E fallback) {
        return *from_name<E>(choice(key, std::string(name_of(fallback)), names_of<E>()));
    }
    bool boolean(std::string_view key, bool fallback);
    std::optional<Fields> table(std::string_view key);
    std::vector<Fields> tables(std::string_view key); // an array of tables, [[key]]

    /// Refuse keys nobody read.
    void finish() const;
    [[noreturn]] void fail(std::string_view key, const std::string& what) const;
    [[noreturn]] void fail_table(const std::string& what) const;
    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }

private:
    const toml::node* find(std::string_view key);
    std::string full(std::string_view key) const;
    double check_number(std::string_view key, const toml::node& n, Range range) const;

    const toml::table* table_;
    std::string path_, file_;
    std::set<std::string, std::less<>> used_;
};

/// "integer", "string", … for messages.
std::string_view toml_type_name(const toml::node& n);

} // namespace vbx
