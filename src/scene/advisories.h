#pragma once
// What a scene models and where its step is at risk (docs/physics.md "Stability advisories"): the text of `verletbox
// check` and the warnings `run` prints before it starts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <verletbox/scene.h>

namespace vbx {

/// Circle pairs overlapping at t = 0 (pairs of two static circles left out) and the deepest.
struct InitialOverlaps {
    std::size_t pairs = 0;
    double worst = 0.0, worst_fraction = 0.0; // m, and of the smaller radius
    std::uint32_t a = 0, b = 0;               // the deepest pair's ids
    bool complete = true;                     // false: kMaxOverlapTests reached, `pairs` is a lower bound
};
/// Pair tests initial_overlaps() makes at most (about a second).
inline constexpr std::size_t kMaxOverlapTests = 20'000'000;
InitialOverlaps initial_overlaps(const Scene& s);

struct Advisory {
    std::string text;
    bool warning = false; // true: the step is likely unstable or too long for the scene
};

/// Upper bound on the highest angular frequency of the scene's springs, rad/s (Gershgorin's
/// bound on M⁻¹K, exact for one spring and for two equal masses); 0 without springs.
double stiffest_omega(const Scene& scene);
/// Fastest travel per step of any moving circle, as a fraction of its radius: speed bound
/// √(v₀² + 2|g|H) (falling the window height H) times h, over r.
double fastest_travel_per_radius(const Scene& scene);

/// Lines describing what the scene models (integrator, forces, velocity needs, sizes).
std::vector<std::string> describe(const Scene& scene);
/// Stability advisories; those with `warning` set are printed by `run` too.
std::vector<Advisory> advisories(const Scene& scene);

} // namespace vbx
