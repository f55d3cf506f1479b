// The closed forms the report measures error against, checked against independent truths:
// the C++17 incomplete elliptic integral (sn is the inverse of F), the differential equations
// themselves by central differences, and RK4 at a fine step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "exact.h"
#include "integrators.h"
#include "pendulum.h"

namespace vbx {
namespace {

// sn(F(φ, k), k) = sin φ and cn = cos φ, dn = √(1 - k² sin² φ), by the definition of sn as the
// inverse of the incomplete integral F (std::ellint_1, computed by Carlson's R_F: another
// algorithm entirely). Up to k = sin 85° (the 170° pendulum) both sides are good to a few ulps
// of u ≤ 30: 5e-14. At k = 0.99999 std::ellint_1 itself loses digits (at φ = -7 its u is off by
// 8e-13 from mpmath's at 40 digits, and sn there agrees with mpmath to 4e-16), hence 2e-12.
TEST(Jacobi, InvertsTheIncompleteEllipticIntegral) {
    for (double k : {0.0, 0.1, 0.5, 0.9, std::sin(85.0 * std::numbers::pi / 180.0), 0.99999}) {
        const double kc = std::sqrt((1.0 - k) * (1.0 + k)), tol = k < 0.999 ? 5e-14 : 2e-12;
        for (double phi = -7.0; phi <= 7.0; phi += 0.013) {
            const JacobiElliptic e = jacobi_elliptic(std::ellint_1(k, phi), k, kc);
            ASSERT_NEAR(e.sn, std::sin(phi), tol) << "k = " << k << ", phi = " << phi;
            ASSERT_NEAR(e.cn, std::cos(phi), tol) << "k = " << k << ", phi = " << phi;
            ASSERT_NEAR(e.dn, std::sqrt(1.0 - k * k * std::sin(phi) * std::sin(phi)), tol);
        }
    }
}

// Real period 4K with K = std::comp_ellint_1(k); u far from 0 is reduced, not lost.
TEST(Jacobi, PeriodIsFourK) {
    for (double k : {0.3, 0.8, 0.99}) {
        const double kc = std::sqrt(1.0 - k * k), K = std::comp_ellint_1(k);
        EXPECT_NEAR(elliptic_k(kc), K, 1e-13);
        EXPECT_NEAR(jacobi_elliptic(K, k, kc).sn, 1.0, 1e-14);
        for (double u : {0.3, 1.7, -2.2})
            EXPECT_NEAR(jacobi_elliptic(u + 40.0 * K, k, kc).sn, jacobi_elliptic(u, k, kc).sn, 1e-12);
    }
}

// θ(t) solves θ'' = -ω₀² sin θ: central differences of step d have truncation θ⁗d²/12
// (≤ ω₀⁴ θ₀ d²/12 ≈ 2.2e-6 at d = 3e-4) and rounding 4δ/d², where δ ≈ 1e-14 is θ's own
// rounding from the argument ω₀t ≈ 35 (its ulp, 7e-15, times dθ/du ≤ 2): 4.4e-7. Together
// under 1e-5. The first derivative matches w to ω₀³ θ₀ d²/6 + δ/d ≈ 5e-7.
TEST(PendulumExact, SolvesTheEquationFromRest) {
    const double omega0 = std::sqrt(9.81), d = 3e-4;
    for (double deg : {10.0, 90.0, 170.0}) {
        const PendulumExact p{deg * std::numbers::pi / 180.0, omega0};
        EXPECT_NEAR(p.at(0.0).q.x, p.theta0, 1e-15);
        EXPECT_NEAR(p.at(0.0).v.x, 0.0, 1e-14);
        for (double t = 0.1; t < 12.0; t += 0.37) {
            const double th = p.at(t).q.x, thp = p.at(t + d).q.x, thm = p.at(t - d).q.x;
            ASSERT_NEAR((thp - 2.0 * th + thm) / (d * d), -omega0 * omega0 * std::sin(th), 1e-5)
                << deg << "° t = " << t;
            ASSERT_NEAR((thp - thm) / (2.0 * d), p.at(t).v.x, 2e-6) << deg << "° t = " << t;
        }
        // Back to θ₀ after one exact period (the AGM form of pendulum.cpp).
        EXPECT_NEAR(p.at(pendulum_period_exact(1.0, 9.81, p.theta0)).q.x, p.theta0, 1e-12);
    }
}

// And against RK4 at h = 5e-4 over 12 s at 170°: RK4's own error there is ~1e-12 (its h⁴ term
// is ~(5e-4)⁴ ω₀⁴ · ω₀t), so 1e-9 leaves room for the conditioning near the top of the swing.
TEST(PendulumExact, AgreesWithFineRk4At170Degrees) {
    const double theta0 = 170.0 * std::numbers::pi / 180.0, g = 9.81, h = 5e-4;
    const PendulumExact p{theta0, std::sqrt(g)};
    PendulumSystem sys{g};
    IntegratorSettings s;
    s.method = Method::rk4;
    IntegratorState st(1);
    st.x[0] = theta0;
    double worst = 0.0;
    for (int k = 0; k < 24000; ++k) {
        step(s, h, sys, st);
        worst = std::max(worst, std::abs(st.x[0] - p.at(st.t).q.x));
    }
    EXPECT_LT(worst, 1e-9);
}

// d(t) solves d'' = -ω²d - 2ζωd' from (d₀, v₀) in each damping regime (differences as above:
// truncation ~ω⁴|d|h²/12 ≈ 1e-7 with ω = 2, rounding ≈ 1e-7).
TEST(OscillatorExact, SolvesTheEquationInEveryRegime) {
    const double d = 1e-4;
    for (double zeta : {0.0, 0.2, 1.0, 2.5}) {
        const OscillatorExact o{{2.0, 1.0}, {0.7, -0.3}, {0.5, 1.1}, 2.0, zeta};
        EXPECT_NEAR(o.at(0.0).q.x, 2.7, 1e-15);
        EXPECT_NEAR(o.at(0.0).v.y, 1.1, 1e-14);
        for (double t = 0.05; t < 6.0; t += 0.29) {
            const Vec2 x = o.at(t).q - o.anchor, xp = o.at(t + d).q - o.anchor, xm = o.at(t - d).q - o.anchor;
            const Vec2 v = o.at(t).v;
            const Vec2 acc = (1.0 / (d * d)) * (xp - 2.0 * x + xm);
            const Vec2 ode = -(o.omega * o.omega) * x - (2.0 * zeta * o.omega) * v;
            ASSERT_NEAR(acc.x, ode.x, 1e-6) << "zeta " << zeta << " t " << t;
            ASSERT_NEAR(acc.y, ode.y, 1e-6) << "zeta " << zeta << " t " << t;
            ASSERT_NEAR((xp.x - xm.x) / (2.0 * d), v.x, 1e-6);
        }
    }
}

} // namespace
} // namespace vbx
