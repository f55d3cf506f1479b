// docs/physics.md "Pendulum": the exact period (AGM form) against independent formulas, the slides' sign-change
// period detector, and the numerical period of the angle system converging to the exact one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <verletbox/scene_load.h>

#include "pendulum.h"
#include "simulation.h"
#include "test_support.h"

namespace vbx {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// T/T₀ = 2K(k)/π, k = sin(θ₀/2): the AGM form agrees with the library's elliptic integral where
// that is well conditioned.
TEST(PendulumPeriod, AgmAgreesWithEllipticIntegral) {
    for (double deg = 5.0; deg <= 150.0; deg += 5.0) {
        const double theta0 = deg * kDeg;
        const double via_k = 2.0 * std::comp_ellint_1(std::sin(0.5 * theta0)) / std::numbers::pi;
        const double ratio = pendulum_period_exact(1.0, 9.81, theta0) / pendulum_period_small_angle(1.0, 9.81);
        EXPECT_NEAR(ratio, via_k, 1e-14 * via_k) << deg << " deg"; // both good to a few ulps here
    }
}

// Known values of the exact period (tables of the complete elliptic integral K): T/T₀ = 1.1803
// at 90°, 3.90 at 179°.
TEST(PendulumPeriod, KnownRatios) {
    const double t0 = pendulum_period_small_angle(1.0, 9.81);
    EXPECT_NEAR(pendulum_period_exact(1.0, 9.81, 90.0 * kDeg) / t0, 1.1803, 5e-5);
    EXPECT_NEAR(pendulum_period_exact(1.0, 9.81, 179.0 * kDeg) / t0, 3.90, 5e-3);
    EXPECT_NEAR(t0, 2.0 * std::numbers::pi * std::sqrt(1.0 / 9.81), 1e-15);
}

// Near θ₀ = π, K(k) = L + (k'²/4)(L - 1) + O(k'⁴ L), L = ln(4/k'), k' = cos(θ₀/2): the AGM form
// keeps its accuracy where the modulus k → 1.
TEST(PendulumPeriod, AgmAccurateNearInverted) {
    for (double deg : {179.9, 179.99, 179.9999}) {
        const double kp = std::cos(0.5 * deg * kDeg);
        const double L = std::log(4.0 / kp);
        const double K = L + 0.25 * kp * kp * (L - 1.0);
        const double ratio = pendulum_period_exact(1.0, 9.81, deg * kDeg) / pendulum_period_small_angle(1.0, 9.81);
        // The neglected O(k'⁴ L) term is below 1e-12 for k' < 1e-3.
        EXPECT_NEAR(ratio, 2.0 * K / std::numbers::pi, 1e-11 * ratio) << deg;
    }
}

// The detector on a sampled w(t) = -sin(2πt/T): crossings at T/2, T, 3T/2, …
TEST(PeriodDetector, RecoversPeriodOfSampledSine) {
    const double T = 2.7, dt = 0.01;
    PeriodDetector d;
    for (int k = 0; k <= 1000; ++k) {
        const double t = k * dt;
        d.observe(t, -std::sin(2.0 * std::numbers::pi * t / T));
    }
    ASSERT_EQ(d.crossings().size(), 7u); // 10 s / 1.35 s: T/2 … 7T/2; w = 0 at t = 0 is not one
    // Linear interpolation of a sine near its zero: error ~ (dt)³ ω²/… ≪ 1e-6 here.
    EXPECT_NEAR(d.period_from_first_crossing(), T, 1e-6);
    EXPECT_NEAR(d.period_from_crossings(), T, 1e-6);
}

TEST(PeriodDetector, ExactZeroCountsOnce) {
    PeriodDetector d;
    d.observe(0.0, 0.0); // release from rest: not a crossing
    d.observe(1.0, -1.0);
    d.observe(2.0, 0.0);  // lands exactly on zero
    d.observe(3.0, 1.0);  // and moves on: the same crossing
    d.observe(4.0, -1.0); // a second crossing, at 3.5
    ASSERT_EQ(d.crossings().size(), 2u);
    EXPECT_DOUBLE_EQ(d.crossings()[0], 2.0);
    EXPECT_DOUBLE_EQ(d.crossings()[1], 3.5);
    EXPECT_TRUE(std::isnan(PeriodDetector{}.period_from_first_crossing()));
}

Scene pendulum_scene(double deg, double h, const char* method = "verlet") {
    return load_scene_string(fmt::format(R"(
[time]
h = {}
duration = 20.0
[integrator]
method = "{}"
[pendulum]
length = 1.0
g = 9.81
theta0_deg = {}
)",
                                         h, method, deg),
                             "pendulum.toml");
}

// The numerical period converges to the AGM period at second order as h halves.
class NumericalPeriod : public ::testing::TestWithParam<double> {};

TEST_P(NumericalPeriod, ConvergesToExact) {
    const double deg = GetParam();
    std::vector<double> hs, errs;
    double exact = 0.0;
    for (double h : {0.004, 0.002, 0.001, 0.0005}) {
        const RunSummary r = run_scene(pendulum_scene(deg, h), {});
        ASSERT_TRUE(r.pendulum);
        exact = r.pendulum->period_exact;
        hs.push_back(h);
        errs.push_back(std::abs(r.pendulum->period_numeric_crossings - exact));
        // The slides' formula from the first crossing tells the same story.
        EXPECT_NEAR(r.pendulum->period_numeric, exact, 1e-4 * exact) << deg << " deg, h = " << h;
    }
    for (std::size_t i = 1; i < errs.size(); ++i) EXPECT_LT(errs[i], errs[i - 1]) << "h = " << hs[i];
    // Verlet's phase error and the linear interpolation of the crossing are both O(h²).
    EXPECT_NEAR(test::fitted_order(hs, errs), 2.0, 0.25) << deg << " deg";
    EXPECT_LT(errs.back(), 1e-6 * exact);
}

INSTANTIATE_TEST_SUITE_P(Pendulum, NumericalPeriod, ::testing::Values(10.0, 90.0, 170.0));

// 10⁶ steps of a conservative system: Verlet's energy error stays bounded (it conserves a
// shadow energy), Euler's grows every step.
TEST(PendulumEnergy, VerletBoundedOverAMillionStepsEulerGrows) {
    const Scene verlet = load_scene_string(R"(
[time]
h = 0.01
duration = 10000.0
[integrator]
method = "verlet"
[pendulum]
length = 1.0
theta0_deg = 60.0
)",
                                           "long.toml");
    const RunSummary r = run_scene(verlet, {});
    EXPECT_EQ(r.steps, 1000000);
    // Shadow-energy oscillation ~ (hω)²/8 relative = 1.2e-4 at hω = 0.031; no secular drift.
    EXPECT_NEAR(r.energy_final, r.energy_initial, 2e-4 * r.energy_initial);

    Scene euler = verlet;
    euler.integrator.method = Method::euler;
    euler.duration = 100.0; // 10⁴ steps are enough to show the growth
    const RunSummary e = run_scene(euler, {});
    EXPECT_GT(e.energy_final, 1.5 * e.energy_initial);
}

} // namespace
} // namespace vbx
