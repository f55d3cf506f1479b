#pragma once
// The pendulum of docs/physics.md "Pendulum" as a 1-DOF angle system: θ'' = -(g/l) sin θ, state [θ, w].
#include <cmath>
#include <span>
#include <vector>

#include <verletbox/pendulum_def.h>

namespace vbx {

/// The angle system the integrators advance.
struct PendulumSystem {
    double g_over_l;
    void acceleration(double, std::span<const double> q, std::span<const double>, std::span<double> a) const {
        a[0] = -g_over_l * std::sin(q[0]);
    }
};

/// Arithmetic–geometric mean, iterated to convergence (quadratic: ~5 rounds in double).
double agm(double a, double b);
/// Exact period 2π√(l/g) / AGM(1, cos(θ₀/2)) of a pendulum released from rest at θ₀.
double pendulum_period_exact(double length, double g, double theta0);
/// Small-angle period T₀ = 2π√(l/g).
double pendulum_period_small_angle(double length, double g);

/// Watches w for sign changes, the slides' way of measuring the period.
class PeriodDetector {
public:
    /// Feed w at each step time t (starting with t = 0).
    void observe(double t, double w);
    /// T = 2[t₁ + |w₁|/(|w₁|+|w₂|)(t₂ - t₁)] at the first crossing: valid from rest. NaN before.
    double period_from_first_crossing() const;
    /// T = 2 (t_last - t_first)/(n - 1) over consecutive crossings, cancelling start-up error.
    /// NaN with fewer than two crossings.
    double period_from_crossings() const;
    const std::vector<double>& crossings() const { return crossings_; }

private:
    bool have_prev_ = false;
    double t_prev_ = 0.0, w_prev_ = 0.0;
    std::vector<double> crossings_;
};

/// Total energy per unit mass·length²: ½w² + (g/l)(1 - cos θ), in 1/s².
inline double pendulum_energy(double g_over_l, double theta, double w) {
    return 0.5 * w * w + g_over_l * (1.0 - std::cos(theta));
}

} // namespace vbx
