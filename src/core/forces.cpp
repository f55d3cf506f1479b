#include "forces.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace vbx {

namespace {
Vec2 at(std::span<const double> a, std::size_t i) { return {a[2 * i], a[2 * i + 1]}; }
void add(std::span<double> f, std::size_t i, Vec2 d) {
    f[2 * i] += d.x;
    f[2 * i + 1] += d.y;
}
} // namespace

namespace {
template <class Spring>
bool any_damped(const std::vector<Spring>& springs) {
    return std::any_of(springs.begin(), springs.end(), [](const Spring& s) { return s.kd != 0.0; });
}
std::size_t one_if(bool declared) { return declared ? 1 : 0; }
bool never(const ForceSet&) { return false; }

// clang-format off
const ForceKind kForceKinds[] = {
    {"gravity",
     [](const ForceSet& f) { return one_if(f.gravity.has_value()); }, never, never,
     [](const ForceSet& f) { return fmt::format("gravity ({:g}, {:g}) m/s^2", f.gravity->x, f.gravity->y); }},
    {"wind",
     [](const ForceSet& f) { return f.winds.size(); }, never,
     [](const ForceSet& f) {
         return std::any_of(f.winds.begin(), f.winds.end(), [](const Wind& w) { return w.field != WindField::uniform; });
     },
     [](const ForceSet& f) {
         std::vector<std::string> w;
         for (const Wind& x : f.winds) w.push_back(fmt::format("wind ({})", wind_field_name(x.field)));
         return fmt::format("{}", fmt::join(w, ", "));
     }},
    {"drag",
     [](const ForceSet& f) { return one_if(f.drag.has_value()); }, [](const ForceSet& f) { return f.drag.has_value(); },
     [](const ForceSet& f) { return f.drag.has_value(); },
     [](const ForceSet& f) { return fmt::format("drag (k = {:g}, n = {:g})", f.drag->k, f.drag->n); }},
    {"viscosity",
     [](const ForceSet& f) { return one_if(f.viscosity.has_value()); },
     [](const ForceSet& f) { return f.viscosity.has_value(); }, [](const ForceSet& f) { return f.viscosity.has_value(); },
     [](const ForceSet& f) { return fmt::format("viscosity (c = {:g})", *f.viscosity); }},
    {"anchor spring",
     [](const ForceSet& f) { return f.anchors.size(); }, [](const ForceSet& f) { return any_damped(f.anchors); },
     [](const ForceSet& f) { return !f.anchors.empty(); },
     [](const ForceSet& f) { return fmt::format("{} anchor spring(s)", f.anchors.size()); }},
    {"spring",
     [](const ForceSet& f) { return f.springs.size(); }, [](const ForceSet& f) { return any_damped(f.springs); },
     [](const ForceSet& f) { return !f.springs.empty(); },
     [](const ForceSet& f) { return fmt::format("{} particle spring(s)", f.springs.size()); }},
};
// clang-format on
} // namespace

std::span<const ForceKind> force_kinds() { return kForceKinds; }

bool ForceSet::empty() const {
    return std::none_of(std::begin(kForceKinds), std::end(kForceKinds),
                        [this](const ForceKind& k) { return k.count(*this) > 0; });
}

bool ForceSet::constant() const {
    return std::none_of(std::begin(kForceKinds), std::end(kForceKinds),
                        [this](const ForceKind& k) { return k.count(*this) > 0 && k.varies(*this); });
}

bool ForceSet::needs_velocity() const {
    return std::any_of(std::begin(kForceKinds), std::end(kForceKinds),
                       [this](const ForceKind& k) { return k.reads_velocity(*this); });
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
