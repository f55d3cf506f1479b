#include "scene_fields.h"

#include <cmath>

#include <fmt/format.h>

#include <verletbox/errors.h>

namespace vbx {

std::string_view toml_type_name(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    default: return "nothing";
    }
}

Fields::Fields(const toml::table& table, std::string path, std::string file)
    : table_(&table), path_(std::move(path)), file_(std::move(file)) {}

std::string Fields::full(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool Fields::has(std::string_view key) const { return table_->contains(key); }

const toml::node* Fields::find(std::string_view key) {
    const toml::node* n = table_->get(key);
    if (n) used_.emplace(key);
    return n;
}

void Fields::fail(std::string_view key, const std::string& what) const {
    const toml::node* n = table_->get(key);
    const auto& src = n ? n->source() : table_->source();
    throw SceneError(file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), full(key), what);
}

void Fields::fail_table(const std::string& what) const {
    const auto& src = table_->source();
    throw SceneError(file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column),
                     path_.empty() ? "(top level)" : path_, what);
}

namespace {
// A TOML number as a double. An integer is converted (rounded to the nearest double): toml++'s
// value<double>() is empty for integers past 2⁵³ that a double cannot hold exactly.
double as_double(const toml::node& n) {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    return n.as_floating_point()->get();
}
} // namespace

double Fields::check_number(std::string_view key, const toml::node& n, Range range) const {
    if (!n.is_number()) fail(key, fmt::format("must be a number, not a {}", toml_type_name(n)));
    const double value = as_double(n);
    if (!std::isfinite(value)) fail(key, fmt::format("must be finite (got {})", value));
    if (range.min_open ? !(value > range.min) : !(value >= range.min))
        fail(key, fmt::format("must be {} {:g} (got {:g})", range.min_open ? ">" : ">=", range.min, value));
    if (value > range.max) fail(key, fmt::format("must be <= {:g} (got {:g})", range.max, value));
    return value;
}

double Fields::number(std::string_view key, std::optional<double> fallback, Range range) {
    const toml::node* n = find(key);
    if (!n) {
        if (!fallback) fail_table(fmt::format("missing required key '{}'", key));
        return *fallback;
    }
    return check_number(key, *n, range);
}

std::optional<double> Fields::optional_number(std::string_view key, Range range) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    return check_number(key, *n, range);
}

std::int64_t Fields::integer(std::string_view key, std::optional<std::int64_t> fallback, std::int64_t min,
                             std::int64_t max) {
    const toml::node* n = find(key);
    if (!n) {
        if (!fallback) fail_table(fmt::format("missing required key '{}'", key));
        return *fallback;
    }
    if (!n->is_integer()) fail(key, fmt::format("must be an integer, not a {}", toml_type_name(*n)));
    const std::int64_t value = n->value<std::int64_t>().value();
    if (value < min || value > max) fail(key, fmt::format("must be in [{}, {}] (got {})", min, max, value));
    return value;
}

Vec2 Fields::vec2(std::string_view key, std::optional<Vec2> fallback, Range range) {
    const toml::node* n = find(key);
    if (!n) {
        if (!fallback) fail_table(fmt::format("missing required key '{}'", key));
        return *fallback;
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
        fail(key, "must be an array of two numbers, [x, y]");
    double xy[2];
    for (std::size_t i = 0; i < 2; ++i) {
        xy[i] = as_double((*a)[i]);
        if (!std::isfinite(xy[i])) fail(key, fmt::format("must be finite (got {})", xy[i]));
        if (xy[i] < range.min || xy[i] > range.max || (range.min_open && xy[i] == range.min))
            fail(key, fmt::format("components must be in {}{:g}, {:g}] (got {:g})", range.min_open ? "(" : "[",
                                  range.min, range.max, xy[i]));
    }
    return {xy[0], xy[1]};
}

std::pair<std::int64_t, std::int64_t> Fields::int_pair(std::string_view key, std::int64_t min, std::int64_t max) {
    const toml::node* n = find(key);
    if (!n) fail_table(fmt::format("missing required key '{}'", key));
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer())
        fail(key, "must be an array of two integers, [nx, ny]");
    const std::int64_t p = (*a)[0].value<std::int64_t>().value(), q = (*a)[1].value<std::int64_t>().value();
    if (p < min || p > max || q < min || q > max)
        fail(key, fmt::format("each must be in [{}, {}] (got [{}, {}])", min, max, p, q));
    return {p, q};
}

std::string Fields::string(std::string_view key, std::optional<std::string> fallback) {
    const toml::node* n = find(key);
    if (!n) {
        if (!fallback) fail_table(fmt::format("missing required key '{}'", key));
        return *fallback;
    }
    if (!n->is_string()) fail(key, fmt::format("must be a string, not a {}", toml_type_name(*n)));
    return std::string(n->value<std::string_view>().value());
}

std::string Fields::choice(std::string_view key, std::optional<std::string> fallback,
                           const std::vector<std::string_view>& choices) {
    std::string s = string(key, std::move(fallback));
    for (auto c : choices)
        if (c == s) return s;
    fail(key, fmt::format("'{}' is not one of: {}", s, fmt::join(choices, ", ")));
}

bool Fields::boolean(std::string_view key, bool fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, fmt::format("must be true or false, not a {}", toml_type_name(*n)));
    return n->value<bool>().value();
}

std::optional<Fields> Fields::table(std::string_view key) {
    const toml::node* n = find(key);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(key, fmt::format("must be a table, not a {}", toml_type_name(*n)));
    return Fields(*n->as_table(), full(key), file_);
}

std::vector<Fields> Fields::tables(std::string_view key) {
    std::vector<Fields> out;
    const toml::node* n = find(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, fmt::format("must be an array of tables ([[{}]]), not a {}", full(key), toml_type_name(*n)));
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* t = (*a)[i].as_table();
        if (!t) fail(key, fmt::format("element {} must be a table", i));
        out.emplace_back(*t, fmt::format("{}[{}]", full(key), i), file_);
    }
    return out;
}

void Fields::finish() const {
    for (auto&& [k, v] : *table_) {
        if (used_.count(k.str())) continue;
        const auto& src = k.source();
        throw SceneError(file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), full(k.str()),
                         "unknown key");
    }
}

} // namespace vbx
