#include "exact.h"

#include <array>
#include <cmath>
#include <numbers>

#include "pendulum.h"

namespace vbx {

double elliptic_k(double kc) { return std::numbers::pi / (2.0 * agm(1.0, kc)); }

JacobiElliptic jacobi_elliptic(double u, double k, double kc) {
    // a₀ = 1, b₀ = kc, c₀ = k; aₙ₊₁ = (aₙ + bₙ)/2, bₙ₊₁ = √(aₙbₙ), cₙ₊₁ = (aₙ - bₙ)/2 until cₙ
    // vanishes; then φ_N = 2^N a_N u and φₙ₋₁ = (φₙ + asin(cₙ sin φₙ / aₙ)) / 2; sn = sin φ₀,
    // cn = cos φ₀. The means converge quadratically: N ≤ 8 for k ≤ 1 - 1e-16.
    constexpr int kMax = 16;
    std::array<double, kMax + 1> a{}, c{};
    a[0] = 1.0;
    c[0] = k;
    double b = kc;
    int n = 0;
    while (n < kMax && std::abs(c[n]) > 1e-17 * a[n]) {
        a[n + 1] = 0.5 * (a[n] + b);
        c[n + 1] = 0.5 * (a[n] - b);
        b = std::sqrt(a[n] * b);
        ++n;
    }
    // Reduce u into [-2K, 2K): the functions have real period 4K, and a small φ_N keeps the
    // back-substitution's asin steps well conditioned.
    const double K = std::numbers::pi / (2.0 * a[n]);
    u -= 4.0 * K * std::floor((u + 2.0 * K) / (4.0 * K));
    double phi = std::ldexp(a[n] * u, n);
    for (int i = n; i > 0; --i) phi = 0.5 * (phi + std::asin(c[i] * std::sin(phi) / a[i]));
    const double sn = std::sin(phi), cn = std::cos(phi);
    return {sn, cn, std::sqrt((1.0 - k * sn) * (1.0 + k * sn))}; // dn = √(1 - k² sn²) > 0
}

ExactPoint OscillatorExact::at(double t) const {
    // Per component, from (d₀, v₀): under-, critically and over-damped closed forms.
    const double w = omega, z = zeta;
    auto solve = [&](double x0, double u0) -> std::array<double, 2> {
        if (z < 1.0) {
            const double wd = w * std::sqrt(1.0 - z * z), e = std::exp(-z * w * t);
            const double c = std::cos(wd * t), s = std::sin(wd * t);
            const double B = (u0 + z * w * x0) / wd; // x = e(x₀ c + B s)
            return {e * (x0 * c + B * s), e * ((-z * w) * (x0 * c + B * s) + wd * (-x0 * s + B * c))};
        }
        if (z == 1.0) {
            const double e = std::exp(-w * t), B = u0 + w * x0;
            return {e * (x0 + B * t), e * (B - w * (x0 + B * t))};
        }
        const double sq = std::sqrt(z * z - 1.0), r1 = -w * (z - sq), r2 = -w * (z + sq);
        const double c2 = (u0 - r1 * x0) / (r2 - r1), c1 = x0 - c2;
        return {c1 * std::exp(r1 * t) + c2 * std::exp(r2 * t), c1 * r1 * std::exp(r1 * t) + c2 * r2 * std::exp(r2 * t)};
    };
    const auto [dx, vx] = solve(d0.x, v0.x);
    const auto [dy, vy] = solve(d0.y, v0.y);
    return {anchor + Vec2{dx, dy}, {vx, vy}};
}

ExactPoint PendulumExact::at(double t) const {
    const double half = 0.5 * std::abs(theta0);
    const double k = std::sin(half), kc = std::cos(half);
    const JacobiElliptic e = jacobi_elliptic(elliptic_k(kc) - omega0 * t, k, kc);
    const double sign = theta0 < 0.0 ? -1.0 : 1.0;
    return {{sign * 2.0 * std::asin(k * e.sn), 0.0}, {sign * -2.0 * k * omega0 * e.cn, 0.0}};
}

} // namespace vbx
