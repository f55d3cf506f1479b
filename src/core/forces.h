#pragma once
// Evaluating the forces of docs/physics.md "Forces" (their definitions: verletbox/force_def.h).
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <verletbox/force_def.h>

namespace vbx {

/// Particle data the forces read: flat arrays indexed by particle id.
struct ForceInputs {
    std::span<const double> x;           // 2N: x0, y0, x1, y1, ...
    std::span<const double> v;           // 2N, or empty when no declared force uses velocity
    std::span<const double> mass;        // N
    std::span<const std::uint8_t> fixed; // N: 1 for static circles, which feel no force
};

/// f += Σ declared forces at time t. f has 2N entries.
void accumulate_forces(const ForceSet& forces, double t, const ForceInputs& in, std::span<double> f);
/// The forces that act on one particle alone (gravity, wind, viscosity, drag, anchor springs),
/// for particles [begin, end): independent ranges can run in parallel.
void accumulate_particle_forces(const ForceSet& forces, double t, const ForceInputs& in, std::span<double> f,
                                std::size_t begin, std::size_t end);
/// Springs between particles, in declaration order (each touches two particles).
void accumulate_spring_forces(const ForceSet& forces, const ForceInputs& in, std::span<double> f);

/// Potential energy of the conservative forces (gravity, springs), J. Wind and drag have none.
double potential_energy(const ForceSet& forces, const ForceInputs& in);

/// Spring force on the first end: -[ks(‖l‖ - r) + kd (l'·l)/‖l‖] l/‖l‖. Zero when ‖l‖ = 0:
/// the direction is undefined there and a zero-length spring pushes nowhere.
Vec2 spring_force(Vec2 l, Vec2 l_dot, double ks, double rest, double kd);

/// Drag -k‖v‖ⁿ v/‖v‖, written as -k‖v‖^(n-1) v so that v = 0 gives 0, never NaN.
Vec2 drag_force(Vec2 v, double k, double n);

/// Wind velocity field v_w(t, x).
Vec2 wind_velocity(const Wind& w, double t, Vec2 x);

} // namespace vbx
