#include "stability.h"

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

namespace vbx {

namespace {

constexpr int kMaxDim = 4;
using Matrix = std::array<std::array<double, kMaxDim>, kMaxDim>;

/// ρ(A) = lim ‖Aⁿ‖^{1/n}, read at n = 2⁴⁰ by squaring 40 times with renormalisation (so nothing
/// overflows): ln ρ ≈ L/2⁴⁰ where A^{2⁴⁰} = e^L M, max|M| = 1. The error is about
/// (ln cond + j ln n)/n for a j-fold Jordan block, ≈ 3e-11 at n = 1.1e12. Repeated eigenvalues
/// that are not defective (staggered's 4×4 map has two) cost nothing, unlike a root finder.
/// At a defective double root (hω = 2 exactly for the Verlet family: λ = -1 twice) the
/// normalised power tends to a nilpotent matrix and its square can round to exactly zero; the
/// estimate made before that is kept (then ≈ 1 + ln(n)/n, n ≈ 2²⁶: 3e-7, "unstable" at the
/// boundary itself).
double spectral_radius(Matrix m, int dim) {
    double log_scale = 0.0;
    for (int it = 0; it < 40; ++it) {
        Matrix sq{};
        double biggest = 0.0;
        for (int i = 0; i < dim; ++i)
            for (int j = 0; j < dim; ++j) {
                double s = 0.0;
                for (int k = 0; k < dim; ++k) s += m[i][k] * m[k][j];
                sq[i][j] = s;
                biggest = std::max(biggest, std::abs(s));
            }
        if (biggest == 0.0) {
            if (it < 2) return 0.0; // A² or A⁴ = 0: nilpotent (dim ≤ 4)
            return std::exp(std::ldexp(log_scale, -it));
        }
        for (int i = 0; i < dim; ++i)
            for (int j = 0; j < dim; ++j) sq[i][j] /= biggest;
        log_scale = 2.0 * log_scale + std::log(biggest);
        m = sq;
    }
    return std::exp(std::ldexp(log_scale, -40));
}

/// a = -ω² d - c d' with ω = 1 (hω is then h): the nondimensional test oscillator.
struct LinearOscillator {
    double c = 0.0; // 2ζ
    void acceleration(double, std::span<const double> x, std::span<const double> v, std::span<double> a) const {
        a[0] = -x[0] - (v.empty() ? 0.0 : c * v[0]);
    }
};

/// The settings and system for `method` at hω on the oscillator with damping ratio ζ.
/// verlet-viscous takes the damping as its δ = 2ζ·hω; the others see a velocity-dependent force.
std::pair<IntegratorSettings, LinearOscillator> oscillator_setup(Method method, double h_omega, double zeta) {
    const bool viscous = method == Method::verlet_viscous;
    IntegratorSettings s;
    s.method = method;
    s.velocity_forces = zeta > 0.0 && !viscous;
    s.delta = viscous ? 2.0 * zeta * h_omega : 0.0;
    return {s, LinearOscillator{viscous ? 0.0 : 2.0 * zeta}};
}

/// The entries of IntegratorState that carry a method's memory from step to step.
/// (The integrator table's memory column, MemorySlot bits in order.)
std::vector<std::vector<double>*> memory(Method m, IntegratorState& st) {
    const std::uint8_t bits = method_info(m).memory;
    std::vector<std::vector<double>*> out;
    for (auto [bit, slot] :
         {std::pair{kX, &st.x}, {kV, &st.v}, {kXPrev, &st.x_prev}, {kVPrev, &st.v_prev}, {kA, &st.a}})
        if (bits & bit) out.push_back(slot);
    return out;
}

} // namespace

double measured_spectral_radius(Method method, double h_omega, double zeta) {
    const auto [s, sys] = oscillator_setup(method, h_omega, zeta);
    const double h = h_omega;

    // Column j of the map: one step from the unit memory e_j, after the start (step ≥ 1).
    IntegratorState probe(1);
    const int dim = static_cast<int>(memory(method, probe).size());
    Matrix a{};
    for (int j = 0; j < dim; ++j) {
        IntegratorState st(1);
        st.step = 1;
        st.t = h;
        st.a_valid = true;
        std::vector<std::vector<double>*> slots = memory(method, st);
        (*slots[j])[0] = 1.0;
        step(s, h, sys, st);
        for (int i = 0; i < dim; ++i) a[i][j] = (*slots[i])[0];
    }
    return spectral_radius(a, dim);
}

double theory_spectral_radius(Method method, double X, double zeta) {
    const double C = 2.0 * zeta * X; // h·c, the damping per step
    Matrix a{};
    switch (method) {
    case Method::euler: // (x, hv) → (x + hv, hv - X² x - C hv)
        a[0] = {1.0, 1.0};
        a[1] = {-X * X, 1.0 - C};
        return spectral_radius(a, 2);
    case Method::verlet: // x⁺ = (2 - X²) x - x⁻ (no damping: plain Verlet refuses v-forces)
        a[0] = {2.0 - X * X, -1.0};
        a[1] = {1.0, 0.0};
        return spectral_radius(a, 2);
    case Method::verlet_backward: // hv = x - x⁻:  x⁺ = (2 - X² - C) x - (1 - C) x⁻
    case Method::verlet_viscous:  // x⁺ = x + (1 - δ)(x - x⁻) - X² x with δ = C: the same map
        a[0] = {2.0 - X * X - C, -(1.0 - C)};
        a[1] = {1.0, 0.0};
        return spectral_radius(a, 2);
    case Method::verlet_pc: {
        // D = x - x⁻; h²a₁ = -X² x - C D; hv = D + h²a₁/2; x⁺ = 2x - x⁻ - X² x - C hv
        //   → x⁺ = [2 - (X² + C)(1 - C/2)] x - [1 - C(1 - C/2)] x⁻.
        const double k = 1.0 - 0.5 * C;
        a[0] = {2.0 - (X * X + C) * k, -(1.0 - C * k)};
        a[1] = {1.0, 0.0};
        return spectral_radius(a, 2);
    }
    case Method::leapfrog: // (x, hv₋½) → (x + hv₊½, hv₊½), hv₊½ = hv₋½ - X² x
        a[0] = {1.0 - X * X, 1.0};
        a[1] = {-X * X, 1.0};
        return spectral_radius(a, 2);
    case Method::velocity_verlet: // memory (x, hv, h²a), a cached from the predicted velocity
        a[0] = {1.0, 1.0, 0.5};
        a[2] = {-X * X, -X * X - C, -0.5 * X * X - C};
        a[1] = {0.5 * a[2][0], 1.0 + 0.5 * a[2][1], 0.5 + 0.5 * a[2][2]};
        return spectral_radius(a, 3);
    case Method::rk4:
    case Method::staggered: {
        // Both act on each eigenvalue λ = -ζ ± i√(1 - ζ²) of the oscillator alone (ω = 1).
        // RK4: R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 with z = hλ. Staggered: the explicit midpoint
        // rule on half steps H = h/2 has roots r of r² - 2Hλ r - 1 = 0, one full step is r².
        const std::complex<double> lambda(-zeta, std::sqrt(std::max(0.0, 1.0 - zeta * zeta)));
        const std::complex<double> z = X * lambda;
        if (method == Method::rk4) return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
        const std::complex<double> hz = 0.5 * z, root = std::sqrt(hz * hz + 1.0);
        return std::max(std::norm(hz + root), std::norm(hz - root)); // |r|² per full step
    }
    }
    return 0.0;
}

double run_growth(Method method, double h_omega, double zeta, int steps) {
    const auto [s, sys] = oscillator_setup(method, h_omega, zeta);
    IntegratorState st(1);
    st.x[0] = 1.0;
    st.v[0] = 0.3;
    const int window = steps / 10;
    double first = 0.0, last = 0.0;
    for (int k = 0; k < steps; ++k) {
        step(s, h_omega, sys, st);
        const double x = std::abs(st.x[0]);
        if (!std::isfinite(x)) return std::numeric_limits<double>::infinity();
        if (k < window) first = std::max(first, x);
        if (k >= steps - window) last = std::max(last, x);
    }
    return last / first;
}

double run_stability_limit(Method method, double zeta, int steps) {
    return largest_stable_h_omega([&](double x) { return run_growth(method, x, zeta, steps) < 10.0 ? 1.0 : 2.0; },
                                  0.02);
}

double measured_stability_limit(Method method, double zeta) {
    return largest_stable_h_omega([&](double x) { return measured_spectral_radius(method, x, zeta); });
}

double theory_stability_limit(Method method, double zeta) {
    if (zeta == 0.0) return stability_limit(method);
    switch (method) {
    case Method::euler: return 2.0 * zeta;
    case Method::verlet_backward:
    case Method::verlet_viscous: return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
    case Method::staggered: return 0.0;
    default: return largest_stable_h_omega([&](double x) { return theory_spectral_radius(method, x, zeta); });
    }
}

} // namespace vbx
