// The stability map: the spectral radius read off the real step() against the hand-derived
// maps and the closed-form limits, and both against plain long runs of the integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "integrators.h"
#include "stability.h"
#include "test_support.h"

namespace vbx {
namespace {

struct Case {
    Method method;
    double zeta;
};

// The (method, ζ) pairs the report maps: Verlet and leapfrog only undamped (they refuse v-forces).
std::vector<Case> cases() {
    std::vector<Case> out;
    for (Method m : all_methods()) {
        if (m != Method::verlet_backward && m != Method::verlet_pc && m != Method::verlet_viscous)
            out.push_back({m, 0.0});
        if (m != Method::verlet && m != Method::leapfrog) out.push_back({m, 0.2});
    }
    return out;
}

// The map from step() and the map derived by hand agree: both are exact linear maps, so their
// radii differ by the estimator's error only (~1e-11, see stability.cpp).
TEST(Stability, MeasuredRadiusMatchesHandDerivedMap) {
    for (const Case& c : cases())
        for (double x : {0.05, 0.3, 0.9, 1.5, 1.99, 2.5, 3.3, 4.5})
            EXPECT_NEAR(measured_spectral_radius(c.method, x, c.zeta), theory_spectral_radius(c.method, x, c.zeta),
                        1e-9 * std::max(1.0, theory_spectral_radius(c.method, x, c.zeta)))
                << method_name(c.method) << " zeta " << c.zeta << " hω " << x;
}

// Closed forms: Euler's ρ = √(1 + h²ω²) undamped and √(1 - 2ζhω + h²ω²) damped.
TEST(Stability, EulerRadiusIsTheClosedForm) {
    for (double x : {1e-3, 0.1, 0.4, 1.0, 2.0}) {
        EXPECT_NEAR(measured_spectral_radius(Method::euler, x, 0.0), std::sqrt(1.0 + x * x), 1e-11);
        EXPECT_NEAR(measured_spectral_radius(Method::euler, x, 0.2), std::sqrt(1.0 - 0.4 * x + x * x), 1e-11);
    }
}

// Measured limits within 2% of theory (the bound; they agree to ~1e-8 in fact), and
// the closed forms docs/physics.md "Integrators" states.
TEST(Stability, LimitsMatchTheory) {
    for (const Case& c : cases()) {
        const double measured = measured_stability_limit(c.method, c.zeta);
        const double theory = theory_stability_limit(c.method, c.zeta);
        if (theory == 0.0) {
            // No stable step: found unstable down to the tolerance's resolution (Euler:
            // √(1 + x²) - 1 > 1e-9 for x > 4.5e-5; staggered damped: ρ - 1 ≈ ζx).
            EXPECT_LT(measured, 1e-4) << method_name(c.method) << " zeta " << c.zeta;
        } else {
            EXPECT_NEAR(measured, theory, 0.02 * theory) << method_name(c.method) << " zeta " << c.zeta;
        }
    }
    EXPECT_NEAR(measured_stability_limit(Method::verlet, 0.0), 2.0, 1e-6);
    EXPECT_NEAR(measured_stability_limit(Method::leapfrog, 0.0), 2.0, 1e-6);
    EXPECT_NEAR(measured_stability_limit(Method::rk4, 0.0), 2.0 * std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(measured_stability_limit(Method::euler, 0.2), 0.4, 1e-6);
    EXPECT_NEAR(measured_stability_limit(Method::verlet_backward, 0.2), 2.0 * (std::sqrt(1.04) - 0.2), 1e-6);
    EXPECT_LT(measured_stability_limit(Method::staggered, 0.2), 1e-4);
}

// The limit means what it says on a plain run: 20,000 steps of step() on the oscillator from
// x = 1, v = 0.3 (both modes excited) at 2% under the limit stay bounded; at 2% over they grow
// by more than 10³ (the slowest growth here is Euler damped at hω = 0.408: ρ = 1.0016, which
// reaches 10³ in ~4,300 steps). And the limit found by such runs alone is within 2% of theory
// (no stable step: under 0.02, the runs' resolution).
TEST(Stability, LongRunsAgreeWithTheLimit) {
    for (const Case& c : cases()) {
        const double limit = theory_stability_limit(c.method, c.zeta);
        const std::string what = std::string(method_name(c.method)) + " zeta " + std::to_string(c.zeta);
        if (limit == 0.0) {
            EXPECT_GT(run_growth(c.method, 0.05, c.zeta), 1e3) << what;
            EXPECT_LT(run_stability_limit(c.method, c.zeta), 0.02) << what;
            continue;
        }
        EXPECT_LT(run_growth(c.method, 0.98 * limit, c.zeta), 10.0) << what;
        EXPECT_GT(run_growth(c.method, 1.02 * limit, c.zeta), 1e3) << what;
        EXPECT_NEAR(run_stability_limit(c.method, c.zeta), limit, 0.02 * limit) << what;
    }
}

// verlet-pc's stable set on the damped spring is two intervals: its Jury condition
// (X² + 4ζX)(1 - ζX) < 4 fails from 2.4047 and holds again near X = 3.92 (until ζX = 1).
TEST(Stability, VerletPcIsStableAgainNearFour) {
    const double zeta = 0.2;
    auto jury = [&](double x) { return (x * x + 4.0 * zeta * x) * (1.0 - zeta * x) < 4.0; };
    for (double x = 0.05; x < 4.9; x += 0.05)
        EXPECT_EQ(measured_spectral_radius(Method::verlet_pc, x, zeta) <= 1.0 + kStabilityTolerance, jury(x))
            << "hω " << x;
}

} // namespace
} // namespace vbx
