#include "integrators.h"

#include <array>

namespace vbx {

namespace {
// Stability limits on the undamped oscillator: Verlet, leapfrog and velocity Verlet share the
// central-difference root |1 - h²ω²/2| ≤ 1, i.e. hω ≤ 2; staggered runs that recurrence on
// half steps of h/2 with a step of h, also hω < 2; RK4's stability region meets the imaginary
// axis at 2√2; Euler's amplification |1 + ihω| > 1 for every h > 0.
// Memory: x and v (Euler, RK4); x and x_prev (Verlet family); x and v_{i-½} (leapfrog);
// x, v, x_{i-½}, v_{i-½} (staggered); x, v and a (velocity Verlet reuses a_{i+1}).
//  method                    name               order evals v-forces v-state verlet mem  hω
// clang-format off
constexpr std::array<MethodInfo, 9> kMethods{{
    {Method::euler,           "euler",           1, 1, true,  true,  false, 2, 0.0},
    {Method::verlet,          "verlet",          2, 1, false, false, true,  2, 2.0},
    {Method::verlet_backward, "verlet-backward", 1, 1, true,  false, true,  2, 2.0},
    {Method::verlet_pc,       "verlet-pc",       2, 2, true,  false, true,  2, 2.0},
    {Method::verlet_viscous,  "verlet-viscous",  1, 1, false, false, true,  2, 2.0},
    {Method::leapfrog,        "leapfrog",        2, 1, false, false, false, 2, 2.0},
    {Method::staggered,       "staggered",       2, 2, true,  true,  false, 4, 2.0},
    {Method::rk4,             "rk4",             4, 4, true,  true,  false, 2, 2.8284271247461903},
    {Method::velocity_verlet, "velocity-verlet", 2, 1, true,  true,  false, 3, 2.0},
}};
// clang-format on

constexpr auto kAll = [] {
    std::array<Method, kMethods.size()> all{};
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = kMethods[i].method;
    return all;
}();
} // namespace

std::span<const MethodInfo> methods() { return kMethods; }
std::span<const Method> all_methods() { return kAll; }

const MethodInfo& method_info(Method m) {
    for (const auto& i : kMethods)
        if (i.method == m) return i;
    return kMethods[0];
}

std::optional<Method> method_from_name(std::string_view name) {
    for (const auto& i : kMethods)
        if (i.name == name) return i.method;
    return std::nullopt;
}

IntegratorState::IntegratorState(std::size_t dof)
    : x(dof, 0.0), v(dof, 0.0), x_prev(dof, 0.0), v_prev(dof, 0.0), a(dof, 0.0), tmp_x(dof, 0.0), tmp_v(dof, 0.0),
      sum_x(dof, 0.0), sum_v(dof, 0.0) {}

} // namespace vbx
