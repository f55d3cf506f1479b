#include "world.h"

#include <cmath>

#include <fmt/format.h>

#include "errors.h"
#include "hash.h"

namespace vbx {

World::World(const Scene& scene)
    : settings_(scene.integrator), h_(scene.h), forces_(scene.forces), state_(2 * scene.particles.size()) {
    const std::size_t n = scene.particles.size();
    mass_.reserve(n);
    inv_mass_.reserve(n);
    radius_.reserve(n);
    group_.reserve(n);
    fixed_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleDef& p = scene.particles[i];
        state_.x[2 * i] = p.position.x;
        state_.x[2 * i + 1] = p.position.y;
        state_.v[2 * i] = p.velocity.x;
        state_.v[2 * i + 1] = p.velocity.y;
        mass_.push_back(p.mass);
        inv_mass_.push_back(p.fixed ? 0.0 : 1.0 / p.mass); // static circles: infinite mass
        radius_.push_back(p.radius);
        group_.push_back(p.group);
        fixed_.push_back(p.fixed ? 1 : 0);
    }
}

void World::acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) {
    std::fill(a.begin(), a.end(), 0.0);
    if (forces_.empty()) return;
    accumulate_forces(forces_, t, {x, v, mass_, fixed_}, a);
    for (std::size_t i = 0; i < mass_.size(); ++i) {
        a[2 * i] *= inv_mass_[i];
        a[2 * i + 1] *= inv_mass_[i];
    }
}

void World::step() {
    integrate();
    // Collision stages (relaxation passes, window clamp) join here in a later version.
    check_finite();
}

void World::integrate() {
    vbx::step(settings_, h_, *this, state_);
    velocity_synced_ = velocity_is_state(settings_.method);
}

void World::check_finite() const {
    // One sum catches any NaN or infinity; only then look for the particle that holds it.
    double sum = 0.0;
    for (double q : state_.x) sum += q;
    if (std::isfinite(sum)) return;
    for (std::size_t i = 0; i < size(); ++i) {
        const double px = state_.x[2 * i], py = state_.x[2 * i + 1];
        if (!std::isfinite(px) || !std::isfinite(py))
            throw RunError(fmt::format("step {} (t = {:g} s): particle {} has a non-finite position ({}, {}); "
                                       "the step is likely unstable for this scene (see `verletbox check`)",
                                       state_.step, state_.t, i, px, py));
    }
    throw RunError(fmt::format("step {}: positions overflow (sum of coordinates is {})", state_.step, sum));
}

std::span<const double> World::velocities() {
    if (!velocity_synced_) {
        sync_velocity(settings_, h_, *this, state_);
        velocity_synced_ = true;
    }
    return state_.v;
}

double World::kinetic_energy() {
    const auto v = velocities();
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        if (!fixed_[i]) e += 0.5 * mass_[i] * (v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1]);
    return e;
}

double World::potential_energy() const { return vbx::potential_energy(forces_, {state_.x, {}, mass_, fixed_}); }

std::string World::state_hash() {
    StateHash hash;
    hash.add(state_.x);
    hash.add(velocities());
    return hash.hex();
}

} // namespace vbx
