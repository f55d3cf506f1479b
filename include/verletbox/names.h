#pragma once
// One name table per enum, used both to read scene files and flags and to print: an enum's
// header specialises EnumNames<E> with a `rows` array next to the enum itself, and
// name_of / from_name / names_of read it. Adding a value: the enum and its row, nothing else.
#include <optional>
#include <string_view>
#include <vector>

namespace vbx {

template <class E>
struct EnumName {
    E value;
    std::string_view name;
};

template <class E>
struct EnumNames; // specialised beside each enum: static constexpr EnumName<E> rows[] = {...};

template <class E>
constexpr std::string_view name_of(E value) {
    for (const EnumName<E>& r : EnumNames<E>::rows)
        if (r.value == value) return r.name;
    return "?";
}

template <class E>
constexpr std::optional<E> from_name(std::string_view name) {
    for (const EnumName<E>& r : EnumNames<E>::rows)
        if (r.name == name) return r.value;
    return std::nullopt;
}

template <class E>
std::vector<std::string_view> names_of() {
    std::vector<std::string_view> out;
    for (const EnumName<E>& r : EnumNames<E>::rows) out.push_back(r.name);
    return out;
}

} // namespace vbx
