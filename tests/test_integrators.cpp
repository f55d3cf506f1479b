// The integrators against closed forms: exact identities where the method has one, fitted
// orders of convergence, discrete periods and stability limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "integrators.h"
#include "test_support.h"

namespace vbx {
namespace {

using test::fitted_order;
using test::integrate;
using test::Oscillator;
using test::Projectile;

IntegratorSettings settings(Method m, VerletStart start = VerletStart::second_order) {
    IntegratorSettings s;
    s.method = m;
    s.start = start;
    s.velocity_forces = accepts_velocity_forces(m);
    return s;
}

// --- exact identities --------------------------------------------------------------------------

// docs/physics.md "Integrators": Euler's position error on a projectile is exactly g h t / 2 (it moves with
// v_i over the whole step, and v_i is the velocity at the start of the step).
TEST(Euler, ProjectileErrorIsExactlyGhtOverTwo) {
    const double g = 9.81, x0 = 2.0, v0 = 7.0;
    for (double h : {0.1, 0.01, 0.001}) {
        IntegratorState st(1);
        st.x[0] = x0;
        st.v[0] = v0;
        Projectile sys{g};
        for (int k = 1; k <= 200; ++k) {
            step(settings(Method::euler), h, sys, st);
            const double t = k * h;
            const double exact = x0 + v0 * t - 0.5 * g * t * t;
            // Rounding only: each of ≤ 200 steps rounds at 1.1e-16 relative to |x| ≤ 1000, so
            // 1e-14 (1 + |x|) per step bounds it; 1e-12 (1 + |x|) is that with margin.
            ASSERT_NEAR(st.x[0] - exact, 0.5 * g * h * t, 1e-12 * (1.0 + std::abs(exact)))
                << "h = " << h << ", step " << k;
            ASSERT_NEAR(st.v[0], v0 - g * t, 1e-12); // Euler's velocity is exact under constant force
        }
    }
}

// The slides' Verlet start x_1 = x_0 + h v_0 misses (h²/2) a_0; Verlet then carries that as a
// velocity error, and on a projectile the error is exactly g h t / 2, the same as Euler's.
TEST(Verlet, SlidesStartOnProjectileHasEulersError) {
    const double g = 9.81, x0 = 2.0, v0 = 7.0;
    for (double h : {0.1, 0.01}) {
        IntegratorState st(1);
        st.x[0] = x0;
        st.v[0] = v0;
        Projectile sys{g};
        for (int k = 1; k <= 100; ++k) {
            step(settings(Method::verlet, VerletStart::slides), h, sys, st);
            const double t = k * h;
            ASSERT_NEAR(st.x[0] - (x0 + v0 * t - 0.5 * g * t * t), 0.5 * g * h * t, 1e-11) << "h = " << h;
        }
    }
}

// With x_1 = x_0 + h v_0 + (h²/2) a_0, Verlet is exact on any quadratic: only rounding is left.
TEST(Verlet, SecondOrderStartIsExactOnProjectile) {
    const double g = 9.81, x0 = 2.0, v0 = 7.0, h = 0.01;
    const IntegratorState st = integrate(Projectile{g}, settings(Method::verlet), h, 300, x0, v0);
    const double t = 300 * h;
    EXPECT_NEAR(st.x[0], x0 + v0 * t - 0.5 * g * t * t, 1e-11); // rounding of 300 steps of size ~10
    EXPECT_NEAR(st.v[0], v0 - g * t, 1e-9);                     // reconstructed v: (x_i - x_{i-1})/h
}

// Fitted order on the projectile: the slides' start is first order (its error is exactly
// g h t / 2, so the fit gives 1 to rounding); the second-order start has no truncation error
// at all on a quadratic, so there is no slope to fit, only rounding. Rounding in the two-step
// form 2x_i - x_{i-1} acts like a velocity error that accumulates: bounded by n² ε |x|max.
TEST(Verlet, ProjectileOrderSlidesOneSecondOrderExact) {
    const double g = 9.81, T = 2.0;
    std::vector<double> hs, slides, second;
    for (int n : {100, 200, 400, 800, 1600}) {
        const double h = T / n, exact = 3.0 * T - 0.5 * g * T * T;
        hs.push_back(h);
        slides.push_back(std::abs(
            integrate(Projectile{g}, settings(Method::verlet, VerletStart::slides), h, n, 0.0, 3.0).x[0] - exact));
        second.push_back(std::abs(integrate(Projectile{g}, settings(Method::verlet), h, n, 0.0, 3.0).x[0] - exact));
    }
    EXPECT_NEAR(fitted_order(hs, slides), 1.0, 1e-6);
    for (std::size_t i = 0; i < hs.size(); ++i) {
        const double n = T / hs[i];
        EXPECT_LT(second[i], n * n * 2.2e-16 * 20.0) << "n = " << n; // |x| ≤ 20 m here
        EXPECT_LT(second[i], 1e-6 * slides[i]);
    }
}

// The minus sign in x_{i+1} = 2x_i - x_{i-1} (the slide's "+" is a typo): at rest with no force
// a particle must stay put; with the slide's sign it would run away as 3^n.
TEST(Verlet, TaylorSignKeepsRestingParticleAtRest) {
    struct NoForce {
        void acceleration(double, std::span<const double>, std::span<const double>, std::span<double> a) const {
            for (double& ai : a) ai = 0.0;
        }
    };
    const IntegratorState st = integrate(NoForce{}, settings(Method::verlet), 0.1, 50, 1.5, 0.0);
    EXPECT_EQ(st.x[0], 1.5);
    const IntegratorState moving = integrate(NoForce{}, settings(Method::verlet), 0.1, 50, 0.0, 2.0);
    EXPECT_NEAR(moving.x[0], 2.0 * 5.0, 1e-12); // uniform motion: x = v t
}

// Euler on x'' = -ω² x: ω²x² + v² is multiplied by exactly 1 + h²ω² each step.
TEST(Euler, OscillatorEnergyGrowsByOnePlusHSquaredOmegaSquared) {
    const Oscillator osc{3.0, 0.0};
    const double h = 0.02;
    IntegratorState st(1);
    st.x[0] = 1.0;
    st.v[0] = -0.5;
    auto energy = [&] { return osc.omega * osc.omega * st.x[0] * st.x[0] + st.v[0] * st.v[0]; };
    for (int k = 0; k < 500; ++k) {
        const double before = energy();
        step(settings(Method::euler), h, osc, st);
        // Relative rounding of a few operations on O(1) numbers.
        ASSERT_NEAR(energy() / before, 1.0 + h * h * osc.omega * osc.omega, 1e-14) << "step " << k;
    }
}

// --- orders of convergence ---------------------------------------------------------------------

struct OrderCase {
    const char* name;
    Method method;
    VerletStart start;
    double zeta;     // 0: harmonic spring; > 0: damped spring
    int base_steps;  // steps for the coarsest h; the sweep doubles it four times
    double expected; // theoretical order
};

std::ostream& operator<<(std::ostream& os, const OrderCase& c) { return os << c.name; }

class Order : public ::testing::TestWithParam<OrderCase> {};

// Fitted order (least squares on log error vs log h over h, h/2, …, h/16) within ±0.1 of theory.
// ω = 2 rad/s, x0 = 1, v0 = 0.5 so a_0 ≠ 0 (the slides' start shows its first-order error);
// T = 5 s. Coarsest h keeps every method in its asymptotic range, finest stays far above
// rounding (rk4's smallest error is ~1e-11).
TEST_P(Order, MatchesTheory) {
    const OrderCase& c = GetParam();
    const double T = 5.0, x0 = 1.0, v0 = 0.5;
    const Oscillator osc{2.0, c.zeta}; // the truth
    IntegratorSettings s = settings(c.method, c.start);
    // verlet-viscous supplies the drag itself (δ = γh, γ = 2ζω) and integrates the undamped spring.
    const bool viscous = c.method == Method::verlet_viscous;
    const Oscillator integrated{osc.omega, viscous ? 0.0 : c.zeta};
    std::vector<double> hs, errs;
    for (int k = 0; k < 5; ++k) {
        const std::int64_t n = static_cast<std::int64_t>(c.base_steps) << k;
        const double h = T / static_cast<double>(n);
        if (viscous) s.delta = 2.0 * c.zeta * osc.omega * h;
        hs.push_back(h);
        errs.push_back(std::abs(integrate(integrated, s, h, n, x0, v0).x[0] - osc.exact(x0, v0, T)));
    }
    EXPECT_NEAR(fitted_order(hs, errs), c.expected, 0.1) << "errors " << errs.front() << " .. " << errs.back();
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, Order,
    ::testing::Values(
        OrderCase{"euler_spring", Method::euler, VerletStart::second_order, 0.0, 4000, 1.0},
        OrderCase{"euler_damped", Method::euler, VerletStart::second_order, 0.2, 4000, 1.0},
        OrderCase{"verlet_spring", Method::verlet, VerletStart::second_order, 0.0, 200, 2.0},
        OrderCase{"verlet_slides_start_spring", Method::verlet, VerletStart::slides, 0.0, 200, 1.0},
        OrderCase{"verlet_backward_damped", Method::verlet_backward, VerletStart::second_order, 0.2, 400, 1.0},
        OrderCase{"verlet_pc_damped", Method::verlet_pc, VerletStart::second_order, 0.2, 200, 2.0},
        OrderCase{"verlet_pc_slides_start_damped", Method::verlet_pc, VerletStart::slides, 0.2, 200, 1.0},
        OrderCase{"verlet_viscous_damped", Method::verlet_viscous, VerletStart::second_order, 0.2, 400, 1.0},
        OrderCase{"leapfrog_spring", Method::leapfrog, VerletStart::second_order, 0.0, 200, 2.0},
        OrderCase{"staggered_spring", Method::staggered, VerletStart::second_order, 0.0, 200, 2.0},
        OrderCase{"rk4_damped", Method::rk4, VerletStart::second_order, 0.2, 50, 4.0},
        OrderCase{"rk4_spring", Method::rk4, VerletStart::second_order, 0.0, 100, 4.0},
        OrderCase{"velocity_verlet_damped", Method::velocity_verlet, VerletStart::second_order, 0.2, 200, 2.0}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

// --- discrete period and stability ---------------------------------------------------------------

// Verlet, leapfrog and velocity Verlet on x'' = -ω²x all follow x_{n+1} - 2x_n + x_{n-1} = -h²ω² x_n,
// whose solutions are cos(nθ + φ) with cos θ = 1 - h²ω²/2: period T_h = 2πh / arccos(1 - h²ω²/2).
class DiscretePeriod : public ::testing::TestWithParam<std::tuple<Method, double>> {};

TEST_P(DiscretePeriod, MatchesArccosFormula) {
    const auto [method, h_omega] = GetParam();
    const double omega = 1.0, h = h_omega / omega;
    Oscillator osc{omega, 0.0};
    IntegratorState st(1);
    st.x[0] = 1.0;
    st.v[0] = 0.0;
    const IntegratorSettings s = settings(method);
    // Upward zero crossings of x, linearly interpolated: each is within h of the truth, so the
    // period averaged over K crossings is good to ~2h/K: with K > 2000, better than 1e-3 h.
    std::vector<double> ups;
    double x_prev = st.x[0], t_prev = 0.0;
    while (ups.size() < 3000) {
        step(s, h, osc, st);
        const double x = st.x[0];
        if (x_prev < 0.0 && x >= 0.0) ups.push_back(t_prev + (-x_prev) / (x - x_prev) * (st.t - t_prev));
        x_prev = x;
        t_prev = st.t;
    }
    const double measured = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
    const double theory = 2.0 * std::numbers::pi * h / std::acos(1.0 - 0.5 * h * h * omega * omega);
    EXPECT_NEAR(measured, theory, 1e-3 * h) << "T_0 = " << 2.0 * std::numbers::pi / omega;
    // And it is not the continuous period: the formula is what is being tested.
    if (h_omega >= 0.5) {
        EXPECT_GT(std::abs(measured - 2.0 * std::numbers::pi / omega), 0.05 * h);
    }
}

INSTANTIATE_TEST_SUITE_P(Integrators, DiscretePeriod,
                         ::testing::Combine(::testing::Values(Method::verlet, Method::leapfrog,
                                                              Method::velocity_verlet),
                                            ::testing::Values(0.1, 0.5, 1.0, 1.5, 1.9)));

// Stable iff hω < 2: bounded at 1.99 for 10⁵ steps, unbounded at 2.01 within 300.
TEST(Verlet, StableBelowHOmegaTwoUnstableAbove) {
    for (Method m : {Method::verlet, Method::leapfrog, Method::velocity_verlet, Method::staggered}) {
        Oscillator osc{1.0, 0.0};
        const IntegratorSettings s = settings(m);
        IntegratorState st(1);
        st.x[0] = 1.0;
        double max_x = 0.0;
        for (int k = 0; k < 100000; ++k) {
            step(s, 1.99, osc, st);
            max_x = std::max(max_x, std::abs(st.x[0]));
        }
        // Verlet with the second-order start gives x_n = cos(nθ) exactly (|x| ≤ 1); leapfrog,
        // velocity Verlet and staggered reach 1/sqrt(1 - h²ω²/4) ≈ 10 at hω = 1.99.
        EXPECT_LT(max_x, 20.0) << method_name(m);
        EXPECT_TRUE(std::isfinite(st.x[0]));

        IntegratorState bad(1);
        bad.x[0] = 1.0;
        for (int k = 0; k < 300; ++k) step(s, 2.01, osc, bad);
        // The growing root is |ρ| ≈ 1.22 per step: 1.22^300 ≈ 1e26.
        EXPECT_GT(std::abs(bad.x[0]), 1e6) << method_name(m);
    }
}

// docs/physics.md "Integrators": staggered is the explicit midpoint rule on half steps. On a damped oscillator
// its parasitic root |ρ| ≈ 1 + (h/2)ζω per half step grows as e^{+ζω t} while the true solution
// decays as e^{-ζω t}: a long damped run must blow up, at that rate.
TEST(Staggered, DampedRunShowsParasiticGrowth) {
    const Oscillator osc{2.0, 0.2}; // decay rate ζω = 0.4 /s
    const double h = 0.01;
    IntegratorState st(1);
    st.x[0] = 1.0;
    auto peak = [&](double t_end) {
        double m = 0.0;
        while (st.t < t_end - 1e-9) {
            step(settings(Method::staggered), h, osc, st);
            m = std::max(m, std::abs(st.x[0]));
        }
        return m;
    };
    peak(100.0);
    const double a = peak(110.0); // peaks over 10 s windows (several periods each)
    peak(140.0);
    const double b = peak(150.0);
    const double rate = std::log(b / a) / 40.0;
    // The true solution decays as e^{-0.4t}: at t = 150 it is 1e-26, the run is at > 1.
    EXPECT_GT(b, 1.0);
    // Growth rate ζω·(1 + O(h²ω²)): within 2% of +0.4.
    EXPECT_NEAR(rate, 0.4, 0.008);
    // RK4 on the same problem decays as it should.
    const IntegratorState rk = integrate(osc, settings(Method::rk4), h, 15000, 1.0, 0.0);
    EXPECT_LT(std::abs(rk.x[0]), 1e-20);
}

// The undamped oscillator is where staggered is neutrally stable: bounded for 10⁶ steps.
TEST(Staggered, UndampedRunStaysBounded) {
    const IntegratorState st = integrate(Oscillator{2.0, 0.0}, settings(Method::staggered), 0.01, 1000000, 1.0, 0.0);
    EXPECT_LT(std::abs(st.x[0]), 1.01); // amplitude 1/sqrt(1 - h²ω²/4) = 1.00005
    EXPECT_GT(std::abs(st.x[0]) + std::abs(st.v[0]), 0.1);
}

// Force evaluations per step match the table (the work unit of the reports).
TEST(Integrators, ForceEvaluationsPerStep) {
    for (Method m : all_methods()) {
        const IntegratorState st = integrate(Oscillator{1.0, 0.1}, settings(m), 0.01, 100, 1.0, 0.0);
        // The first step of a Verlet-family method or velocity Verlet has one set-up evaluation.
        EXPECT_NEAR(static_cast<double>(st.force_evals), 100.0 * evals_per_step(m), 1.0 + evals_per_step(m))
            << method_name(m);
    }
}

TEST(Integrators, NamesRoundTrip) {
    for (Method m : all_methods()) EXPECT_EQ(method_from_name(method_name(m)), m);
    EXPECT_FALSE(method_from_name("verlett"));
}

} // namespace
} // namespace vbx
