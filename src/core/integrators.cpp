#include "integrators.h"

#include <array>

namespace vbx {

namespace {
struct MethodInfo {
    Method method;
    std::string_view name;
    int order;
    bool velocity_forces;
    int evals;
    double stable_h_omega; // on x'' = -ω² x
};

// Stability limits on the undamped oscillator: Verlet, leapfrog and velocity Verlet share the
// central-difference root |1 - h²ω²/2| ≤ 1, i.e. hω ≤ 2; staggered runs that recurrence on
// half steps of h/2 with a step of h, also hω < 2; RK4's stability region meets the imaginary
// axis at 2√2; Euler's amplification |1 + ihω| > 1 for every h > 0.
constexpr std::array<MethodInfo, 9> kMethods{{
    {Method::euler, "euler", 1, true, 1, 0.0},
    {Method::verlet, "verlet", 2, false, 1, 2.0},
    {Method::verlet_backward, "verlet-backward", 1, true, 1, 2.0},
    {Method::verlet_pc, "verlet-pc", 2, true, 2, 2.0},
    {Method::verlet_viscous, "verlet-viscous", 1, false, 1, 2.0},
    {Method::leapfrog, "leapfrog", 2, false, 1, 2.0},
    {Method::staggered, "staggered", 2, true, 2, 2.0},
    {Method::rk4, "rk4", 4, true, 4, 2.8284271247461903},
    {Method::velocity_verlet, "velocity-verlet", 2, true, 1, 2.0},
}};

const MethodInfo& info(Method m) {
    for (const auto& i : kMethods)
        if (i.method == m) return i;
    return kMethods[0];
}

constexpr std::array<Method, 9> kAll{
    Method::euler,          Method::verlet,   Method::verlet_backward, Method::verlet_pc,
    Method::verlet_viscous, Method::leapfrog, Method::staggered,       Method::rk4,
    Method::velocity_verlet};
} // namespace

std::string_view method_name(Method m) { return info(m).name; }
int method_order(Method m) { return info(m).order; }
bool accepts_velocity_forces(Method m) { return info(m).velocity_forces; }
int evals_per_step(Method m) { return info(m).evals; }
double stability_limit(Method m) { return info(m).stable_h_omega; }
std::span<const Method> all_methods() { return kAll; }

std::optional<Method> method_from_name(std::string_view name) {
    for (const auto& i : kMethods)
        if (i.name == name) return i.method;
    return std::nullopt;
}

std::optional<VerletStart> verlet_start_from_name(std::string_view name) {
    if (name == "slides") return VerletStart::slides;
    if (name == "second-order") return VerletStart::second_order;
    return std::nullopt;
}

std::string_view verlet_start_name(VerletStart s) { return s == VerletStart::slides ? "slides" : "second-order"; }

bool velocity_is_state(Method m) {
    return m == Method::euler || m == Method::staggered || m == Method::rk4 || m == Method::velocity_verlet;
}

IntegratorState::IntegratorState(std::size_t dof)
    : x(dof, 0.0), v(dof, 0.0), x_prev(dof, 0.0), v_prev(dof, 0.0), a(dof, 0.0), tmp_x(dof, 0.0), tmp_v(dof, 0.0),
      sum_x(dof, 0.0), sum_v(dof, 0.0) {}

} // namespace vbx
