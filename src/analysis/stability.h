#pragma once
// Linear stability of the integrators on the test oscillator d'' = -ω² d - 2ζω d'.
//
// On a linear problem one step of any method is a linear map of its memory (x and v, or x and
// x_prev, …). `measured_spectral_radius` reads that map off the real `step()` by stepping unit
// states, so what it measures is the code; `theory_spectral_radius` builds the same map by hand
// from the method's formula. A run is stable when the spectral radius ρ ≤ 1.
#include <string_view>

#include "integrators.h"

namespace vbx {

/// Stable when ρ ≤ 1 + kStabilityTolerance. The tolerance sits above the estimator's own error
/// (about 1e-11, see spectral_radius in stability.cpp) and decides the resolution: Euler's
/// ρ = √(1 + h²ω²) on the undamped oscillator is found unstable for every hω above 4.5e-5.
inline constexpr double kStabilityTolerance = 1e-9;

/// ρ of one step of `method` at hω = h_omega on the oscillator with damping ratio ζ, measured
/// on integrators.h. verlet-viscous takes its drag from δ = 2ζ·hω (the force itself then has
/// none); the other methods see the damping as a velocity-dependent force.
double measured_spectral_radius(Method method, double h_omega, double zeta);

/// ρ from the hand-derived map of each method (Euler's [[1, h], [-hω², 1 - 2ζhω]], the Verlet
/// recurrences' companion matrices, RK4's Taylor polynomial R(hλ), staggered's half-step
/// midpoint roots, velocity Verlet with its cached acceleration).
double theory_spectral_radius(Method method, double h_omega, double zeta);

/// Largest hω with every step up to it stable: scanned on a grid of `scan_step` up to `max`,
/// then bisected to 1e-12. 0 when no step is stable; `max` when all are.
template <class Rho>
double largest_stable_h_omega(Rho&& rho, double scan_step = 0.005, double max = 6.0);

/// The plain-run check of the same thing: `steps` steps of step() on the oscillator (ω = 1)
/// from x = 1, v = 0.3, so both roots of a two-step method are excited. Returns the largest |x|
/// over the last tenth of the run over the largest over the first tenth (∞ on overflow).
double run_growth(Method method, double h_omega, double zeta, int steps = 20000);
/// Largest hω whose plain run grows by less than 10×, scanned in steps of 0.02 and bisected.
/// Its resolution is a growth per step ρ - 1 ≈ ln 10 / (0.9 steps) = 1.3e-4 at 20,000 steps: it
/// lands just past the true limit (Euler damped 0.4007), and finds Euler undamped unstable only
/// above hω ≈ 0.015.
double run_stability_limit(Method method, double zeta, int steps = 20000);

/// The same for each side, with the closed forms where they exist (docs/physics.md "Integrators"): undamped,
/// Verlet/leapfrog/velocity Verlet/staggered 2, RK4 2√2, Euler 0; damped, Euler 2ζ,
/// verlet-backward and verlet-viscous 2(√(1+ζ²) - ζ), staggered 0 (its parasitic root).
double measured_stability_limit(Method method, double zeta);
double theory_stability_limit(Method method, double zeta);

// ---------------------------------------------------------------------------------------------

template <class Rho>
double largest_stable_h_omega(Rho&& rho, double scan_step, double max) {
    auto stable = [&](double x) { return rho(x) <= 1.0 + kStabilityTolerance; };
    double lo = 0.0, hi = scan_step;
    while (stable(hi)) {
        lo = hi;
        hi += scan_step;
        if (hi > max) return max;
    }
    while (hi - lo > 1e-12 * hi) {
        const double mid = 0.5 * (lo + hi);
        (stable(mid) ? lo : hi) = mid;
    }
    return lo;
}

} // namespace vbx
