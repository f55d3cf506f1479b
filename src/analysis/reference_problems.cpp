#include "reference_problems.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include <verletbox/errors.h>
#include <verletbox/world.h>

namespace vbx {

namespace {

[[noreturn]] void refuse(const Scene& s, const std::string& why) {
    throw std::invalid_argument(
        fmt::format("{}: not a reference problem (one particle under gravity alone, one on an anchor spring of "
                    "rest length 0, or a pendulum from rest): {}",
                    s.source, why));
}

bool only_gravity(const ForceSet& f) {
    return f.winds.empty() && !f.drag && !f.viscosity && f.anchors.empty() && f.springs.empty();
}

} // namespace

ReferenceProblem reference_problem(const Scene& s) {
    ReferenceProblem p;
    p.name = std::filesystem::path(s.source).stem().string();
    p.scene = s;
    p.velocity_forces = s.forces.needs_velocity();
    if (s.collisions) refuse(s, "it declares collisions");

    if (s.pendulum) {
        const PendulumDef& d = *s.pendulum;
        if (d.omega0 != 0.0) refuse(s, "the pendulum does not start from rest");
        p.truth = ReferenceProblem::Truth::pendulum;
        p.omega = std::sqrt(d.g / d.length);
        p.pendulum = {d.theta0, p.omega};
        p.mass = d.bob_mass;
        p.scale = std::abs(d.theta0);
        return p;
    }
    if (s.particles.size() != 1) refuse(s, fmt::format("it has {} particles", s.particles.size()));
    const ParticleDef& q = s.particles[0];
    p.mass = q.mass;
    if (s.forces.anchors.empty()) {
        if (!s.forces.gravity || !only_gravity(s.forces)) refuse(s, "a free particle must feel gravity alone");
        p.truth = ReferenceProblem::Truth::projectile;
        p.projectile = {q.position, q.velocity, *s.forces.gravity};
        // Size of the motion: the largest distance from the start over the run.
        const double T = s.duration;
        p.scale = std::max(length(p.projectile.at(T).q - q.position), length(p.projectile.at(0.5 * T).q - q.position));
        return p;
    }
    const AnchorSpring& a = s.forces.anchors[0];
    if (s.forces.anchors.size() != 1 || s.forces.gravity || s.forces.winds.size() || s.forces.drag ||
        s.forces.viscosity || !s.forces.springs.empty())
        refuse(s, "a spring problem must have one anchor spring and no other force");
    if (a.rest != 0.0) refuse(s, "the anchor spring's rest length is not 0 (the motion would not be linear)");
    const Vec2 d0 = q.position - a.anchor;
    // Damping K_d acts along the spring, l̂(l̂·v): linear damping only while v stays along l.
    if (a.kd != 0.0 && std::abs(d0.x * q.velocity.y - d0.y * q.velocity.x) > 1e-12 * length(d0) * length(q.velocity))
        refuse(s, "a damped spring must start moving along its own line");
    p.truth = ReferenceProblem::Truth::oscillator;
    p.ks = a.ks;
    p.omega = std::sqrt(a.ks / q.mass);
    p.zeta = a.kd / (2.0 * std::sqrt(a.ks * q.mass));
    p.oscillator = {a.anchor, d0, q.velocity, p.omega, p.zeta};
    p.scale = std::hypot(length(d0), length(q.velocity) / p.omega);
    return p;
}

ExactPoint ReferenceProblem::exact(double t) const {
    switch (truth) {
    case Truth::projectile: return projectile.at(t);
    case Truth::oscillator: return oscillator.at(t);
    case Truth::pendulum: return pendulum.at(t);
    }
    return {};
}

double ReferenceProblem::energy(Vec2 q, Vec2 v) const {
    switch (truth) {
    case Truth::projectile: return 0.5 * mass * dot(v, v) - mass * dot(projectile.g, q);
    case Truth::oscillator: {
        const Vec2 d = q - oscillator.anchor;
        return 0.5 * mass * dot(v, v) + 0.5 * ks * dot(d, d);
    }
    case Truth::pendulum: {
        const double l = scene.pendulum->length;
        return mass * l * l * pendulum_energy(omega * omega, q.x, v.x);
    }
    }
    return 0.0;
}

std::string ReferenceProblem::description() const {
    switch (truth) {
    case Truth::projectile: return "x(t) = x₀ + v₀t + gt²/2";
    case Truth::oscillator:
        return zeta == 0.0
                   ? fmt::format("harmonic, ω = {:g} rad/s: d(t) = d₀ cos ωt + (v₀/ω) sin ωt", omega)
                   : fmt::format("damped, ω₀ = {:g} rad/s, ζ = {:g}: d(t) = e^(-ζω₀t)(A cos ω_d t + B sin ω_d t)",
                                 omega, zeta);
    case Truth::pendulum:
        return fmt::format("θ₀ = {:g}°, ω₀ = {:.4g} rad/s: θ(t) = 2 asin(k sn(K - ω₀t, k)), k = sin(θ₀/2)",
                           pendulum.theta0 * 180.0 / std::numbers::pi, omega);
    }
    return {};
}

Suitability suitable_integrators(const ReferenceProblem& p) {
    Suitability s;
    auto run = [&](Method m, VerletStart start = VerletStart::second_order, std::string label = {}) {
        s.run.push_back({label.empty() ? std::string(method_name(m)) : label, m, start});
    };
    auto skip = [&](Method m, std::string why) { s.skipped.emplace_back(std::string(method_name(m)), std::move(why)); };
    run(Method::euler);
    if (p.velocity_forces) {
        skip(Method::verlet, "refused: its force would need v, which plain Verlet does not have");
        run(Method::verlet_backward);
        run(Method::verlet_pc);
        run(Method::verlet_pc, VerletStart::slides, "verlet-pc-slides-start");
        const bool linear_drag = p.truth == ReferenceProblem::Truth::oscillator;
        if (linear_drag)
            run(Method::verlet_viscous);
        else
            skip(Method::verlet_viscous, "the damping is not a linear drag δ/h could stand for");
        skip(Method::leapfrog, "refused: its force would need v, which leapfrog does not carry at t");
    } else {
        run(Method::verlet);
        run(Method::verlet, VerletStart::slides, "verlet-slides-start");
        skip(Method::verlet_backward, "no force reads v: step for step the same as verlet");
        skip(Method::verlet_pc, "no force reads v: step for step the same as verlet");
        skip(Method::verlet_viscous, "no drag to model: δ = 0 is verlet, δ > 0 changes the problem");
        run(Method::leapfrog);
    }
    run(Method::staggered);
    run(Method::rk4);
    run(Method::velocity_verlet);
    return s;
}

// --- ProblemRun ----------------------------------------------------------------------------------

ProblemRun::ProblemRun(const ReferenceProblem& problem, const IntegratorChoice& choice, double h) : h_(h) {
    settings_.method = choice.method;
    settings_.start = choice.start;
    settings_.velocity_forces = problem.velocity_forces;
    if (problem.scene.pendulum) {
        pendulum_.g_over_l = problem.omega * problem.omega;
        angle_.x[0] = problem.pendulum.theta0;
        angle_.v[0] = 0.0;
        return;
    }
    Scene scene = problem.scene;
    scene.h = h;
    if (choice.method == Method::verlet_viscous) {
        // The spring's damping K_d d' becomes the integrator's drag γ = K_d/m = δ/h.
        AnchorSpring& a = scene.forces.anchors[0];
        settings_.delta = a.kd / problem.mass * h;
        a.kd = 0.0;
        settings_.velocity_forces = false;
    }
    scene.integrator = settings_;
    world_ = std::make_unique<World>(scene, 1);
}

ProblemRun::~ProblemRun() = default;

void ProblemRun::step() {
    synced_ = false;
    if (world_) {
        world_->step();
        return;
    }
    vbx::step(settings_, h_, pendulum_, angle_);
    if (!(std::abs(angle_.x[0]) < 1e150) || !std::isfinite(angle_.v[0]))
        throw RunError(fmt::format("step {}: the pendulum's state is non-finite or runaway", angle_.step));
}

double ProblemRun::time() const { return world_ ? world_->time() : angle_.t; }

std::int64_t ProblemRun::force_evaluations() const { return world_ ? world_->force_evaluations() : angle_.force_evals; }

Vec2 ProblemRun::position() const {
    if (!world_) return {angle_.x[0], 0.0};
    const auto x = world_->positions();
    return {x[0], x[1]};
}

Vec2 ProblemRun::velocity() {
    if (world_) {
        const auto v = world_->velocities();
        return {v[0], v[1]};
    }
    if (!synced_) sync_velocity(settings_, h_, pendulum_, angle_);
    synced_ = true;
    return {angle_.v[0], 0.0};
}

} // namespace vbx
