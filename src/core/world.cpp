// vbx::World: the public face of the solver (verletbox/world.h), and the checks a world
// definition must pass.
#include <verletbox/world.h>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "solver.h"

namespace vbx {

namespace {
bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
} // namespace

std::string check_world_def(const WorldDef& d) {
    if (!(std::isfinite(d.width) && d.width > 0.0 && std::isfinite(d.height) && d.height > 0.0))
        return "width and height must be finite and > 0";
    if (!(std::isfinite(d.h) && d.h > 0.0)) return "h must be finite and > 0";
    if (!(std::isfinite(d.integrator.delta) && d.integrator.delta >= 0.0))
        return "integrator.delta must be finite and >= 0";
    if (d.forces.needs_velocity() && !accepts_velocity_forces(d.integrator.method))
        return fmt::format("a declared force reads the velocity, which {} does not have",
                           method_name(d.integrator.method));
    const std::size_t n = d.particles.size();
    if (n > std::size_t{1} << 31) return "more than 2^31 particles";
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleDef& p = d.particles[i];
        if (!finite(p.position) || !finite(p.velocity))
            return fmt::format("particles[{}]: position and velocity must be finite", i);
        if (!(std::isfinite(p.mass) && p.mass > 0.0)) return fmt::format("particles[{}].mass must be > 0", i);
        if (!(std::isfinite(p.radius) && p.radius > 0.0)) return fmt::format("particles[{}].radius must be > 0", i);
        if (!(p.restitution >= 0.0 && p.restitution <= 1.0))
            return fmt::format("particles[{}].restitution must be in [0, 1]", i);
        if (!(std::isfinite(p.friction) && p.friction >= 0.0))
            return fmt::format("particles[{}].friction must be finite and >= 0", i);
    }
    for (std::size_t k = 0; k < d.forces.springs.size(); ++k) {
        const Spring& s = d.forces.springs[k];
        if (s.a >= n || s.b >= n || s.a == s.b)
            return fmt::format("springs[{}]: ends must be two different particles below {}", k, n);
    }
    for (std::size_t k = 0; k < d.forces.anchors.size(); ++k)
        if (d.forces.anchors[k].particle >= n) return fmt::format("anchors[{}].particle must be below {}", k, n);
    if (const auto& c = d.collisions) {
        if (c->passes < 1) return "collisions.passes must be >= 1";
        if (!(c->wall_restitution >= 0.0 && c->wall_restitution <= 1.0))
            return "collisions.wall_restitution must be in [0, 1]";
        if (!(std::isfinite(c->wall_friction) && c->wall_friction >= 0.0))
            return "collisions.wall_friction must be finite and >= 0";
        if (!(std::isfinite(c->restitution_threshold) && c->restitution_threshold >= 0.0))
            return "collisions.restitution_threshold must be finite and >= 0";
        if (c->warm_start && (c->mode != RelaxMode::gauss_seidel || c->broad_phase != BroadPhase::grid ||
                              c->response != ContactResponse::velocity))
            return "collisions.warm_start needs mode gauss-seidel, broad_phase grid and response velocity";
    }
    return {};
}

namespace {
const WorldDef& checked(const WorldDef& def) {
    if (std::string why = check_world_def(def); !why.empty()) throw std::invalid_argument("world definition: " + why);
    return def;
}
} // namespace

World::World(const WorldDef& def, unsigned threads, const SeparationProgress& progress)
    : solver_(std::make_unique<Solver>(checked(def), threads, std::nullopt, progress)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step() { solver_->step(); }
void World::step(std::int64_t count) {
    for (std::int64_t i = 0; i < count; ++i) solver_->step();
}

std::size_t World::size() const { return solver_->size(); }
double World::time() const { return solver_->time(); }
std::int64_t World::steps_taken() const { return solver_->steps_taken(); }
std::int64_t World::force_evaluations() const { return solver_->force_evaluations(); }
unsigned World::threads() const { return solver_->threads(); }
std::span<const double> World::positions() const { return solver_->positions(); }
std::span<const double> World::velocities() const { return solver_->velocities(); }
std::span<const double> World::masses() const { return solver_->masses(); }
std::span<const double> World::radii() const { return solver_->radii(); }
std::span<const std::uint8_t> World::fixed() const { return solver_->fixed(); }
double World::kinetic_energy() const { return solver_->kinetic_energy(); }
double World::potential_energy() const { return solver_->potential_energy(); }
OverlapStats World::overlap_stats() const { return solver_->overlap_stats(); }
InitialSeparation World::initial_separation() const { return solver_->initial_separation(); }
std::string World::state_hash() const { return solver_->state_hash(); }
void World::acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) const {
    solver_->acceleration_by_id(t, x, v, a);
}

} // namespace vbx
