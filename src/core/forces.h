#pragma once
// The forces of README "Forces", as plain data. Only what a scene declares is stored, and only what
// is stored is computed.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <verletbox/vec2.h>

namespace vbx {

enum class WindField {
    uniform, // v_w = velocity
    gust,    // v_w(t) = velocity · (1 + amplitude · sin(2π frequency t))
    shear,   // v_w(x) = velocity · y / scale   (a boundary layer: still at y = 0)
};

/// f_w = c v_w(t, x): the slides' wind, independent of the particle's own velocity.
struct Wind {
    WindField field = WindField::uniform;
    Vec2 velocity;          // m/s
    double c = 1.0;         // N·s/m
    double amplitude = 0.0; // gust: relative amplitude
    double frequency = 0.0; // gust: Hz
    double scale = 1.0;     // shear: height at which v_w = velocity, m
};

/// f_d = -k ‖v‖ⁿ v/‖v‖, zero at v = 0.
struct Drag {
    double k = 0.0; // N·(s/m)ⁿ
    double n = 2.0;
};

/// Hooke spring from a fixed anchor to one particle: f = -[K_s(‖l‖ - r) + K_d (l'·l)/‖l‖] l/‖l‖,
/// l = x - anchor, l' = v (K_d = 0 is the slides' undamped spring).
struct AnchorSpring {
    std::uint32_t particle = 0;
    Vec2 anchor;
    double ks = 0.0, rest = 0.0, kd = 0.0;
};

/// Damped spring between particles a and b: f_a as above with l = x_a - x_b, l' = v_a - v_b;
/// f_b = -f_a.
struct Spring {
    std::uint32_t a = 0, b = 0;
    double ks = 0.0, rest = 0.0, kd = 0.0;
};

struct ForceSet {
    std::optional<Vec2> gravity; // g, m/s²: f = m g
    std::vector<Wind> winds;
    std::optional<Drag> drag;
    std::optional<double> viscosity; // c: f = -c v
    std::vector<AnchorSpring> anchors;
    std::vector<Spring> springs;

    bool empty() const;
    /// Does any declared force read the velocity? (decides which integrators may run it)
    bool needs_velocity() const;
};

std::string_view wind_field_name(WindField f);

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
