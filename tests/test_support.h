#pragma once
// Small systems with closed-form solutions, and a driver that integrates them: the independent
// truths the integrator tests compare against.
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "exact.h"
#include "fit.h"
#include "integrators.h"

namespace vbx::test {

/// x'' = -ω² x - 2ζω x'.
struct Oscillator {
    double omega = 1.0, zeta = 0.0;
    void acceleration(double, std::span<const double> x, std::span<const double> v, std::span<double> a) const {
        for (std::size_t i = 0; i < x.size(); ++i)
            a[i] = -omega * omega * x[i] - (v.empty() ? 0.0 : 2.0 * zeta * omega * v[i]);
    }
    /// Closed-form x(t) from x0, v0 for under-, critically and over-damped cases (exact.h's,
    /// itself checked against the equation in test_exact.cpp).
    double exact(double x0, double v0, double t) const {
        return OscillatorExact{{}, {x0, 0.0}, {v0, 0.0}, omega, zeta}.at(t).q.x;
    }
};

/// x'' = -g.
struct Projectile {
    double g = 9.81;
    void acceleration(double, std::span<const double>, std::span<const double>, std::span<double> a) const {
        for (double& ai : a) ai = -g;
    }
};

/// Integrate a 1-DOF system from (x0, v0) for `steps` steps; the state at the end (v synced).
template <class System>
IntegratorState integrate(System sys, IntegratorSettings s, double h, std::int64_t steps, double x0, double v0) {
    IntegratorState st(1);
    st.x[0] = x0;
    st.v[0] = v0;
    for (std::int64_t k = 0; k < steps; ++k) step(s, h, sys, st);
    sync_velocity(s, h, sys, st);
    return st;
}

using vbx::fitted_order;

inline std::string scene_path(const std::string& name) { return std::string(VERLETBOX_SCENES_DIR) + "/" + name; }

inline std::string frame_name(std::size_t i) {
    std::string n = std::to_string(i);
    return "frame_" + std::string(6 - n.size(), '0') + n + ".png";
}

} // namespace vbx::test
