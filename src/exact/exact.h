#pragma once
// Closed-form solutions of the report's reference problems: the truths the work–precision
// sweeps measure error against.
#include <verletbox/vec2.h>

namespace vbx {

/// Jacobi elliptic functions sn, cn, dn of u for modulus k.
struct JacobiElliptic {
    double sn, cn, dn;
};
/// By the AGM (descending Landen) scheme of DLMF 22.20(ii), for 0 ≤ k < 1 with complementary
/// modulus kc = √(1 - k²) passed in (cos θ₀/2 for a pendulum: exact where 1 - k² would cancel).
/// u is first reduced modulo the real period 4K.
JacobiElliptic jacobi_elliptic(double u, double k, double kc);
/// Complete elliptic integral of the first kind K = π / (2 AGM(1, kc)).
double elliptic_k(double kc);

/// A state of the truth: a position (or the pendulum's angle in x) and its rate.
struct ExactPoint {
    Vec2 q, v;
};

/// x(t) = x₀ + v₀ t + g t²/2.
struct ProjectileExact {
    Vec2 x0, v0, g;
    ExactPoint at(double t) const { return {x0 + t * v0 + (0.5 * t * t) * g, v0 + t * g}; }
};

/// d'' = -ω² d - 2ζω d' for the displacement d = x - anchor, any ζ ≥ 0, per component.
struct OscillatorExact {
    Vec2 anchor, d0, v0;
    double omega = 1.0, zeta = 0.0;
    ExactPoint at(double t) const;
};

/// θ'' = -ω₀² sin θ released from rest at θ₀ (|θ₀| < π):
///   θ(t) = 2 asin(k sn(K - ω₀t | k²)),  w(t) = -2kω₀ cn(K - ω₀t | k²),  k = sin(θ₀/2).
/// (Check: at t = 0, sn(K) = 1 and cn(K) = 0, so θ = θ₀ and w = 0; differentiating θ with
/// dn² = 1 - k² sn² gives w, and w' = -ω₀² sin θ follows from sin θ = 2k sn dn.)
struct PendulumExact {
    double theta0 = 0.0, omega0 = 1.0;
    ExactPoint at(double t) const; // q.x = θ, v.x = w
};

} // namespace vbx
