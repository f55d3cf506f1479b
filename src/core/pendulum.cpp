#include "pendulum.h"

#include <limits>
#include <numbers>

namespace vbx {

double agm(double a, double b) {
    // Converges quadratically; stop when the two means agree to the last bit or stop moving.
    for (int i = 0; i < 64 && a != b; ++i) {
        const double an = 0.5 * (a + b);
        const double bn = std::sqrt(a * b);
        if (an == a && bn == b) break;
        a = an;
        b = bn;
    }
    return a;
}

double pendulum_period_small_angle(double length, double g) { return 2.0 * std::numbers::pi * std::sqrt(length / g); }

double pendulum_period_exact(double length, double g, double theta0) {
    // T = 4√(l/g) K(sin(θ₀/2)) = 2π√(l/g) / AGM(1, cos(θ₀/2)); the AGM form keeps full precision
    // as θ₀ → π, where K's modulus approaches 1 and comp_ellint_1 loses digits.
    return pendulum_period_small_angle(length, g) / agm(1.0, std::cos(0.5 * std::abs(theta0)));
}

void PeriodDetector::observe(double t, double w) {
    // A crossing lies between t₁ and t₂ when w₁ w₂ ≤ 0 and w₁ ≠ 0: so w = 0 at t = 0 (release
    // from rest) is not a crossing, and a step landing exactly on w = 0 counts once.
    if (have_prev_ && w_prev_ != 0.0 && w_prev_ * w <= 0.0) {
        const double frac = std::abs(w_prev_) / (std::abs(w_prev_) + std::abs(w));
        crossings_.push_back(t_prev_ + frac * (t - t_prev_));
    }
    have_prev_ = true;
    t_prev_ = t;
    w_prev_ = w;
}

double PeriodDetector::period_from_first_crossing() const {
    if (crossings_.empty()) return std::numeric_limits<double>::quiet_NaN();
    return 2.0 * crossings_.front();
}

double PeriodDetector::period_from_crossings() const {
    if (crossings_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    return 2.0 * (crossings_.back() - crossings_.front()) / static_cast<double>(crossings_.size() - 1);
}

} // namespace vbx
