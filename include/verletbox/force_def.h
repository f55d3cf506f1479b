#pragma once
// The forces of docs/physics.md "Forces", as plain data: what a scene or a program declares. Only what is
// declared is stored, and only what is stored is computed. Adding a force kind: its struct and
// ForceSet member here, its term in forces.cpp, its keys in the scene reader.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <verletbox/names.h>
#include <verletbox/vec2.h>

namespace vbx {

enum class WindField {
    uniform, // v_w = velocity
    gust,    // v_w(t) = velocity · (1 + amplitude · sin(2π frequency t))
    shear,   // v_w(x) = velocity · y / scale   (a boundary layer: still at y = 0)
};

template <>
struct EnumNames<WindField> {
    static constexpr EnumName<WindField> rows[] = {
        {WindField::uniform, "uniform"}, {WindField::gust, "gust"}, {WindField::shear, "shear"}};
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
    /// Is every declared force the same at any time, position and velocity? (then each
    /// particle's acceleration is too, and the solver works it out once)
    bool constant() const;
};

inline std::string_view wind_field_name(WindField f) { return name_of(f); }

/// The force kinds as one table (forces.cpp): what ForceSet::empty(), needs_velocity(),
/// `check`'s description and the Box2D adapter ask about forces, asked of every kind in turn.
/// Adding a force: its struct and ForceSet member here, its row and its term in forces.cpp, its
/// keys in the scene reader.
struct ForceKind {
    std::string_view name;
    std::size_t (*count)(const ForceSet& f);    // how many of this kind are declared
    bool (*reads_velocity)(const ForceSet& f);  // does a declared one read the velocity?
    bool (*varies)(const ForceSet& f);          // does a declared one change with t, x or v?
    std::string (*describe)(const ForceSet& f); // for `check`, when declared
};
std::span<const ForceKind> force_kinds();

} // namespace vbx
