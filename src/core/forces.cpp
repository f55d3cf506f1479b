#include "forces.h"

#include <cmath>
#include <numbers>

namespace vbx {

namespace {
Vec2 at(std::span<const double> a, std::size_t i) { return {a[2 * i], a[2 * i + 1]}; }
void add(std::span<double> f, std::size_t i, Vec2 d) {
    f[2 * i] += d.x;
    f[2 * i + 1] += d.y;
}
} // namespace

bool ForceSet::empty() const {
    return !gravity && winds.empty() && !drag && !viscosity && anchors.empty() && springs.empty();
}

bool ForceSet::needs_velocity() const {
    if (drag || viscosity) return true;
    for (const auto& s : anchors)
        if (s.kd != 0.0) return true;
    for (const auto& s : springs)
        if (s.kd != 0.0) return true;
    return false;
}

Vec2 spring_force(Vec2 l, Vec2 l_dot, double ks, double rest, double kd) {
    const double len = length(l);
    if (len == 0.0) return {};
    const Vec2 u = (1.0 / len) * l;
    return -(ks * (len - rest) + kd * dot(l_dot, u)) * u;
}

Vec2 drag_force(Vec2 v, double k, double n) {
    const double speed = length(v);
    if (speed == 0.0) return {};
    return -(k * std::pow(speed, n - 1.0)) * v;
}

Vec2 wind_velocity(const Wind& w, double t, Vec2 x) {
    switch (w.field) {
    case WindField::uniform: return w.velocity;
    case WindField::gust: return (1.0 + w.amplitude * std::sin(2.0 * std::numbers::pi * w.frequency * t)) * w.velocity;
    case WindField::shear: return (x.y / w.scale) * w.velocity;
    }
    return {};
}

void accumulate_particle_forces(const ForceSet& forces, double t, const ForceInputs& in, std::span<double> f,
                                std::size_t begin, std::size_t end) {
    const bool have_v = !in.v.empty();
    // Per particle, the same order as ever: gravity, winds, viscosity, drag, anchors.
    for (std::size_t i = begin; i < end; ++i) {
        if (in.fixed[i] != 0) continue;
        Vec2 sum{f[2 * i], f[2 * i + 1]};
        if (forces.gravity) sum = sum + in.mass[i] * *forces.gravity;
        for (const Wind& w : forces.winds) sum = sum + w.c * wind_velocity(w, t, at(in.x, i));
        if (have_v && forces.viscosity) sum = sum + (-*forces.viscosity) * at(in.v, i);
        if (have_v && forces.drag) sum = sum + drag_force(at(in.v, i), forces.drag->k, forces.drag->n);
        f[2 * i] = sum.x;
        f[2 * i + 1] = sum.y;
    }
    for (const AnchorSpring& s : forces.anchors) {
        if (s.particle < begin || s.particle >= end || in.fixed[s.particle] != 0) continue;
        const Vec2 v = have_v ? at(in.v, s.particle) : Vec2{};
        add(f, s.particle, spring_force(at(in.x, s.particle) - s.anchor, v, s.ks, s.rest, s.kd));
    }
}

void accumulate_spring_forces(const ForceSet& forces, const ForceInputs& in, std::span<double> f) {
    const bool have_v = !in.v.empty();
    for (const Spring& s : forces.springs) {
        const Vec2 l_dot = have_v ? at(in.v, s.a) - at(in.v, s.b) : Vec2{};
        const Vec2 fa = spring_force(at(in.x, s.a) - at(in.x, s.b), l_dot, s.ks, s.rest, s.kd);
        if (in.fixed[s.a] == 0) add(f, s.a, fa);
        if (in.fixed[s.b] == 0) add(f, s.b, -fa);
    }
}

void accumulate_forces(const ForceSet& forces, double t, const ForceInputs& in, std::span<double> f) {
    accumulate_particle_forces(forces, t, in, f, 0, in.mass.size());
    accumulate_spring_forces(forces, in, f);
}

double potential_energy(const ForceSet& forces, const ForceInputs& in) {
    double e = 0.0;
    const std::size_t n = in.mass.size();
    if (forces.gravity)
        for (std::size_t i = 0; i < n; ++i)
            if (in.fixed[i] == 0) e -= in.mass[i] * dot(*forces.gravity, at(in.x, i)); // V = -m g·x
    auto stretch = [](Vec2 l, double rest) { return length(l) - rest; };
    for (const AnchorSpring& s : forces.anchors) {
        const double d = stretch(at(in.x, s.particle) - s.anchor, s.rest);
        e += 0.5 * s.ks * d * d;
    }
    for (const Spring& s : forces.springs) {
        const double d = stretch(at(in.x, s.a) - at(in.x, s.b), s.rest);
        e += 0.5 * s.ks * d * d;
    }
    return e;
}

} // namespace vbx
