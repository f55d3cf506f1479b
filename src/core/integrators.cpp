#include "integrators.h"

#include <array>

namespace vbx {

namespace {
static_assert(
    [] {
        for (std::size_t i = 0; i < kMethods.size(); ++i)
            if (static_cast<std::size_t>(kMethods[i].method) != i) return false;
        return true;
    }(),
    "the integrator table's rows follow the enum's order (method_info indexes it)");

constexpr auto kAll = [] {
    std::array<Method, kMethods.size()> all{};
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = kMethods[i].method;
    return all;
}();
} // namespace

std::span<const Method> all_methods() { return kAll; }

std::optional<Method> method_from_name(std::string_view name) {
    for (const auto& i : kMethods)
        if (i.name == name) return i.method;
    return std::nullopt;
}

IntegratorState::IntegratorState(std::size_t dof)
    : x(dof, 0.0), v(dof, 0.0), x_prev(dof, 0.0), v_prev(dof, 0.0), a(dof, 0.0), tmp_x(dof, 0.0), tmp_v(dof, 0.0),
      sum_x(dof, 0.0), sum_v(dof, 0.0) {}

} // namespace vbx
