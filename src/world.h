#pragma once
// The particle world: flat arrays indexed by particle id, advanced by World::step().
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "forces.h"
#include "integrators.h"
#include "scene.h"

namespace vbx {

class World {
public:
    explicit World(const Scene& scene);

    /// One step h: integrate the declared forces, then check that the state is finite.
    void step();

    std::size_t size() const { return mass_.size(); }
    double time() const { return state_.t; }
    std::int64_t steps_taken() const { return state_.step; }
    std::int64_t force_evaluations() const { return state_.force_evals; }
    std::span<const double> positions() const { return state_.x; } // 2N, x0 y0 x1 y1 …
    /// Velocities at the current time (reconstructed for the Verlet family; see sync_velocity).
    std::span<const double> velocities();
    std::span<const double> masses() const { return mass_; }
    std::span<const double> radii() const { return radius_; }
    std::span<const std::uint8_t> fixed() const { return fixed_; }

    double kinetic_energy();
    double potential_energy() const;
    /// FNV-1a over the raw bits of positions and velocities at the current time.
    std::string state_hash();

    /// q'' = f(t, x, v)/m for every coordinate: the System the integrators advance.
    void acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a);

private:
    void integrate();
    void check_finite() const;

    IntegratorSettings settings_;
    double h_;
    ForceSet forces_;
    IntegratorState state_;
    bool velocity_synced_ = true;
    std::vector<double> mass_, inv_mass_, radius_;
    std::vector<std::uint32_t> group_;
    std::vector<std::uint8_t> fixed_;
};

} // namespace vbx
