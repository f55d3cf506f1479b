#pragma once
// The time integrators a world can use, as data: their names, and the one table that says what
// each method is (docs/physics.md "Integrators"). The code that steps them is private to the core.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <verletbox/names.h>

namespace vbx {

enum class Method {
    euler,           // s_{i+1} = s_i + h s'(t_i, s_i)                                   order 1
    verlet,          // x_{i+1} = 2x_i - x_{i-1} + h² A(t_i, x_i)                        order 2
    verlet_backward, // v_i = (x_i - x_{i-1})/h, then the Verlet rule with A(t_i,x_i,v_i) order 1 in v
    verlet_pc,       // predict v with a backward difference, correct with a central one order 2
    verlet_viscous,  // x_{i+1} = x_i + (1-δ)(x_i - x_{i-1}) + h² A                      drag γ = δ/h
    leapfrog,        // v_{i+½} = v_{i-½} + h A(t_i,x_i); x_{i+1} = x_i + h v_{i+½}       order 2
    staggered,       // "método intercalado": explicit midpoint on half steps of h/2      order 2
    rk4,             // classical Runge–Kutta, reference                                 order 4
    velocity_verlet, // x += h v + h²/2 a; v += h/2 (a + a_new), reference               order 2
};

/// How the Verlet family makes x_1 from x_0 and v_0.
enum class VerletStart {
    slides,       // x_1 = x_0 + h v_0: first order (the projectile error is exactly g h t / 2)
    second_order, // x_1 = x_0 + h v_0 + (h²/2) A(0, x_0, v_0)
};

template <>
struct EnumNames<VerletStart> {
    static constexpr EnumName<VerletStart> rows[] = {{VerletStart::slides, "slides"},
                                                     {VerletStart::second_order, "second-order"}};
};

struct IntegratorSettings {
    Method method = Method::verlet;
    VerletStart start = VerletStart::second_order;
    double delta = 0.0;           // verlet-viscous: δ per step (dimensionless)
    bool velocity_forces = false; // does A depend on v? (decided by the declared forces)
};

/// The state vectors a method carries from step to step (each 2N), as bits of MethodInfo::memory,
/// in this order.
enum MemorySlot : std::uint8_t { kX = 1, kV = 2, kXPrev = 4, kVPrev = 8, kA = 16 };

/// One row of the integrator table: everything the rest of the code asks about a method.
/// Adding a method: its enum value and its row below, its update in integrators.h step().
struct MethodInfo {
    Method method;
    std::string_view name;  // as scene files and flags spell it
    int order;              // global order of accuracy in x on a smooth problem the method suits
    int evals;              // force evaluations per step once started
    bool velocity_forces;   // has a velocity to give forces that read it
    bool velocity_is_state; // v at t is state (else reconstructed from x - x_prev or v_{i-½})
    bool verlet_family;     // x_{i+1} from x_i and x_{i-1}: starts from x_0, v_0 (VerletStart)
    std::uint8_t memory;    // MemorySlot bits: what is kept between steps (velocity Verlet reuses a)
    double stable_h_omega;  // largest stable h·ω on x'' = -ω² x (0: none, as for Euler)
};

/// The table, in the order of docs/physics.md "Integrators" and of the enum.
// Stability limits on the undamped oscillator: Verlet, leapfrog and velocity Verlet share the
// central-difference root |1 - h²ω²/2| ≤ 1, i.e. hω ≤ 2; staggered runs that recurrence on
// half steps of h/2 with a step of h, also hω < 2; RK4's stability region meets the imaginary
// axis at 2√2; Euler's amplification |1 + ihω| > 1 for every h > 0.
// Memory: x and v (Euler, RK4); x and x_prev (Verlet family); x and v_{i-½} (leapfrog);
// x, v, x_{i-½}, v_{i-½} (staggered); x, v and a (velocity Verlet reuses a_{i+1}).
// clang-format off
inline constexpr std::array<MethodInfo, 9> kMethods{{
    {Method::euler,           "euler",           1, 1, true,  true,  false, kX | kV, 0.0},
    {Method::verlet,          "verlet",          2, 1, false, false, true,  kX | kXPrev, 2.0},
    {Method::verlet_backward, "verlet-backward", 1, 1, true,  false, true,  kX | kXPrev, 2.0},
    {Method::verlet_pc,       "verlet-pc",       2, 2, true,  false, true,  kX | kXPrev, 2.0},
    {Method::verlet_viscous,  "verlet-viscous",  1, 1, false, false, true,  kX | kXPrev, 2.0},
    {Method::leapfrog,        "leapfrog",        2, 1, false, false, false, kX | kVPrev, 2.0},
    {Method::staggered,       "staggered",       2, 2, true,  true,  false, kX | kV | kXPrev | kVPrev, 2.0},
    {Method::rk4,             "rk4",             4, 4, true,  true,  false, kX | kV, 2.8284271247461903},
    {Method::velocity_verlet, "velocity-verlet", 2, 1, true,  true,  false, kX | kV | kA, 2.0},
}};
// clang-format on

inline std::span<const MethodInfo> methods() { return kMethods; }
inline const MethodInfo& method_info(Method m) { return kMethods[static_cast<std::size_t>(m)]; }
std::optional<Method> method_from_name(std::string_view name);
inline std::optional<VerletStart> verlet_start_from_name(std::string_view name) { return from_name<VerletStart>(name); }
inline std::string_view verlet_start_name(VerletStart s) { return name_of(s); }

// Shorthands for one column of the table.
std::span<const Method> all_methods(); // the table's order (integrators.cpp)
inline std::string_view method_name(Method m) { return method_info(m).name; }
inline int method_order(Method m) { return method_info(m).order; }
inline int evals_per_step(Method m) { return method_info(m).evals; }
inline bool accepts_velocity_forces(Method m) { return method_info(m).velocity_forces; }
inline bool velocity_is_state(Method m) { return method_info(m).velocity_is_state; }
inline double stability_limit(Method m) { return method_info(m).stable_h_omega; }

} // namespace vbx
