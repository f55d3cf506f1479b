#pragma once
// The particle world (docs/architecture.md): flat arrays indexed by particle id, advanced one
// step h at a time. Results depend on the definition alone, never on the thread count.
// One thread at a time may use a World: its readers keep caches (velocities, positions by id).
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <verletbox/world_def.h>

namespace vbx {

/// Overlaps and contacts of a state, over every pair once, leaving out pairs of two static
/// circles (pegs may overlap each other by design).
struct OverlapStats {
    std::size_t overlapping = 0; // pairs with ‖d‖ < r₁ + r₂
    std::size_t contacts = 0;    // pairs with ‖d‖ < (r₁ + r₂)(1 + 1e-3): touching or overlapping
    double max_overlap = 0.0, mean_overlap = 0.0;                   // m, over overlapping pairs
    double max_overlap_fraction = 0.0, mean_overlap_fraction = 0.0; // overlap / min(r₁, r₂)
};

/// The separation of circles placed overlapping, before the first step (docs/physics.md
/// "Contacts"): pushes as positions only, until no pass moves a circle by more than rounding
/// or the cap is reached. Overlap it leaves (at the cap, or where circles that cannot all fit
/// stop moving) is pushed apart by the steps, and that push can become speed: energy the scene
/// did not start with.
struct InitialSeparation {
    int passes = 0;              // passes taken (0 without collisions or overlaps to separate)
    int cap = 0;                 // passes allowed: 20,000, or 1,024 for circles that cannot fit
    bool stopped_at_cap = false; // the last pass still moved some circle
};

/// Told after each pass of that separation: the passes so far and the cap. For a progress
/// line (a jam of 100,000 circles takes about 8,000 passes, most of a minute); it must not use
/// the World being built. An exception it throws ends the separation and leaves the World's
/// constructor (`run` stops there on Ctrl-C).
using SeparationProgress = std::function<void(int passes, int cap)>;

class Solver;

class World {
public:
    /// Throws std::invalid_argument with check_world_def()'s reason when `def` cannot make a
    /// world. `threads`: workers for the parallel stages (1 or more; results do not depend on it).
    /// `progress`, when given, is told how the separation before the first step goes.
    explicit World(const WorldDef& def, unsigned threads = 1, const SeparationProgress& progress = {});
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;

    /// One step h: integrate the declared forces, resolve contacts and clamp to the window (when
    /// the definition has collisions), then check that the state is finite (RunError if not).
    void step();
    /// `count` steps.
    void step(std::int64_t count);

    std::size_t size() const;
    double time() const;
    std::int64_t steps_taken() const;
    std::int64_t force_evaluations() const; // integration work, from the start
    unsigned threads() const;

    std::span<const double> positions() const; // 2N: x0 y0 x1 y1 …, m
    /// Velocities at the current time, 2N, m/s. For methods that do not carry v (the Verlet
    /// family, leapfrog) it is reconstructed on first read after a step, second-order accurate,
    /// with one force evaluation that is not counted as integration work and changes nothing
    /// of the motion.
    std::span<const double> velocities() const;
    std::span<const double> masses() const;      // N, kg
    std::span<const double> radii() const;       // N, m
    std::span<const std::uint8_t> fixed() const; // N: 1 for static circles

    double kinetic_energy() const;   // J
    double potential_energy() const; // J: gravity and springs (wind and drag have none)
    /// Overlaps and contacts of the current state (all zero without collisions).
    OverlapStats overlap_stats() const;
    /// How the separation of circles placed overlapping went, before the first step.
    InitialSeparation initial_separation() const;
    /// FNV-1a over the raw bits of positions and velocities at the current time, 16 hex digits.
    std::string state_hash() const;

    /// q'' = f(t, x, v)/m for any state (2N each): the system the integrators advance.
    void acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) const;

private:
    std::unique_ptr<Solver> solver_;
};

} // namespace vbx
