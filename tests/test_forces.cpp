// The forces of docs/physics.md "Forces", each against its formula or a closed-form motion, run through the
// World so that the scene loader and the force code are what is tested.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "forces.h"
#include "test_support.h"

namespace vbx {
namespace {

Scene scene(const std::string& body) { return load_scene_string(body, "test.toml"); }

// Drag -k‖v‖ⁿ v/‖v‖ at v = 0 is 0 for every n, never NaN; elsewhere its magnitude is k‖v‖ⁿ.
TEST(Drag, ZeroAtRestAndMagnitudeKVToTheN) {
    for (double n : {0.0, 0.5, 1.0, 2.0, 3.0}) {
        const Vec2 f0 = drag_force({0.0, 0.0}, 0.3, n);
        EXPECT_EQ(f0.x, 0.0);
        EXPECT_EQ(f0.y, 0.0);
        const Vec2 v{3.0, -4.0}; // ‖v‖ = 5
        const Vec2 f = drag_force(v, 0.3, n);
        EXPECT_NEAR(length(f), 0.3 * std::pow(5.0, n), 1e-12 * std::pow(5.0, n));
        EXPECT_LT(dot(f, v), 0.0); // opposes the motion
        // Tiny speeds stay finite even for n < 1.
        EXPECT_TRUE(std::isfinite(drag_force({1e-300, 0.0}, 0.3, n).x));
    }
}

// A particle starting at rest under drag (and nothing else) stays exactly at rest, finite.
TEST(Drag, ParticleAtRestStaysFinite) {
    World w(scene(R"(
[time]
h = 0.01
duration = 1.0
[integrator]
method = "verlet-pc"
[[particles]]
pos = [5.0, 5.0]
[forces.drag]
k = 1.0
n = 0.5
)"));
    for (int k = 0; k < 100; ++k) w.step();
    EXPECT_EQ(w.positions()[0], 5.0);
    EXPECT_EQ(w.velocities()[1], 0.0);
}

// Terminal velocity under gravity and quadratic drag: m g = k v², v_t = sqrt(m g / k).
TEST(Drag, ReachesTerminalVelocity) {
    World w(scene(R"(
[world]
height = 1000.0
[time]
h = 0.001
duration = 20.0
[integrator]
method = "rk4"
[[particles]]
pos = [5.0, 900.0]
mass = 2.0
[forces.gravity]
g = [0.0, -9.81]
[forces.drag]
k = 0.5
n = 2.0
)"));
    for (int k = 0; k < 20000; ++k) w.step();
    // v(t) = -v_t tanh(g t / v_t): after 20 s (≈ 45 time constants) equal to v_t to rounding.
    EXPECT_NEAR(w.velocities()[1], -std::sqrt(2.0 * 9.81 / 0.5), 1e-9);
}

// Viscosity f = -c v: v(t) = v0 e^{-c t / m}.
TEST(Viscosity, ExponentialDecay) {
    World w(scene(R"(
[time]
h = 0.001
duration = 2.0
[integrator]
method = "rk4"
[[particles]]
pos = [1.0, 1.0]
vel = [2.0, 0.0]
mass = 0.5
[forces.viscosity]
c = 0.25
)"));
    for (int k = 0; k < 2000; ++k) w.step();
    // x(t) = x0 + v0 m/c (1 - e^{-ct/m}); RK4 at h c/m = 5e-4: error ~1e-16, rounding dominates.
    const double rate = 0.25 / 0.5;
    EXPECT_NEAR(w.velocities()[0], 2.0 * std::exp(-rate * 2.0), 1e-12);
    EXPECT_NEAR(w.positions()[0], 1.0 + 2.0 / rate * (1.0 - std::exp(-rate * 2.0)), 1e-12);
}

// Wind fields: f = c v_w(t, x), uniform, gust (in t) and shear (in x), read off the World's
// accelerations a = f/m at chosen t and x.
TEST(Wind, FieldsVaryAsDeclared) {
    Scene s = scene(R"(
[world]
height = 10.0
[time]
h = 0.01
duration = 1.0
[[particles]]
pos = [1.0, 2.5]
mass = 2.0
[[forces.wind]]
velocity = [1.0, 0.0]
c = 0.5
[[forces.wind]]
field = "gust"
velocity = [0.0, 2.0]
amplitude = 0.5
frequency = 0.25
c = 1.0
[[forces.wind]]
field = "shear"
velocity = [4.0, 0.0]
scale = 5.0
c = 0.1
)");
    World w(s);
    std::vector<double> x = {1.0, 2.5}, a(2);
    w.acceleration(1.0, x, {}, a); // gust at t = 1: sin(2π·0.25·1) = 1 → v_w = 2·1.5 = 3
    // uniform 0.5·1 + shear 0.1·4·(2.5/5) = 0.5 + 0.2 = 0.7 N in x; gust 3 N in y; m = 2 kg.
    EXPECT_NEAR(a[0], 0.7 / 2.0, 1e-15);
    EXPECT_NEAR(a[1], 3.0 / 2.0, 1e-15);
    x = {1.0, 5.0};
    w.acceleration(0.0, x, {}, a); // gust at t = 0: v_w = 2; shear at y = scale: full 4 m/s
    EXPECT_NEAR(a[0], (0.5 + 0.4) / 2.0, 1e-15);
    EXPECT_NEAR(a[1], 2.0 / 2.0, 1e-15);
}

// Hooke spring on an anchor, undamped: x(t) = A cos(ωt), ω = sqrt(ks/m).
TEST(AnchorSpring, HarmonicMotion) {
    World w(scene(R"(
[time]
h = 0.001
duration = 3.0
[integrator]
method = "rk4"
[[particles]]
pos = [2.8, 2.0]
mass = 0.5
[[forces.anchor]]
particle = 0
anchor = [2.0, 2.0]
ks = 8.0
rest = 0.5
)"));
    for (int k = 0; k < 3000; ++k) w.step();
    const double omega = std::sqrt(8.0 / 0.5);
    // Stretch 0.3 about rest 0.5 (less than the rest length, so the particle never reaches the
    // anchor, where the spring's direction flips): x = 2 + 0.5 + 0.3 cos(ωt).
    // RK4 at hω = 0.004: truncation ~1e-12.
    EXPECT_NEAR(w.positions()[0], 2.5 + 0.3 * std::cos(omega * 3.0), 1e-9);
    EXPECT_NEAR(w.positions()[1], 2.0, 1e-15);
}

// The damped spring between two particles against the closed forms for ζ < 1, = 1, > 1.
// Relative coordinate l = x_a - x_b obeys μ l'' = -ks (l - r) - kd l', μ = m_a m_b/(m_a + m_b).
class DampedSpring : public ::testing::TestWithParam<double> {};

TEST_P(DampedSpring, MatchesClosedForm) {
    const double zeta = GetParam();
    const double ma = 1.0, mb = 3.0, mu = ma * mb / (ma + mb), ks = 12.0, rest = 1.0;
    const double omega = std::sqrt(ks / mu), kd = 2.0 * zeta * std::sqrt(ks * mu);
    World w(scene(fmt::format(R"(
[time]
h = 0.0005
duration = 4.0
[integrator]
method = "rk4"
[[particles]]
pos = [2.0, 5.0]
mass = {}
[[particles]]
pos = [3.5, 5.0]
vel = [0.3, 0.0]
mass = {}
[[forces.spring]]
a = 0
b = 1
ks = {}
kd = {}
rest = {}
)",
                              ma, mb, ks, kd, rest)));
    // l = x_a - x_b = -1.5 along x: |l| - r starts at 0.5, d|l|/dt = +0.3 (b moves away).
    const test::Oscillator rel{omega, zeta};
    const std::int64_t steps = 8000;
    double total_momentum0 = ma * 0.0 + mb * 0.3;
    for (std::int64_t k = 0; k < steps; ++k) w.step();
    const auto x = w.positions();
    const auto v = w.velocities();
    const double stretch = (x[2] - x[0]) - rest;
    // RK4 at hω = 0.0035: truncation ~1e-12; 1e-9 leaves room for rounding over 8000 steps.
    EXPECT_NEAR(stretch, rel.exact(0.5, 0.3, 4.0), 1e-9) << "zeta = " << zeta;
    // f_b = -f_a: momentum is conserved to rounding.
    EXPECT_NEAR(ma * v[0] + mb * v[2], total_momentum0, 1e-12);
    EXPECT_NEAR(x[1], 5.0, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Forces, DampedSpring, ::testing::Values(0.2, 1.0, 2.5));

// The spring force formula, term by term, and zero-length springs give 0 rather than NaN.
TEST(Spring, FormulaAndZeroLength) {
    const Vec2 f = spring_force({3.0, 4.0}, {1.0, 0.0}, 2.0, 1.0, 0.5);
    // ‖l‖ = 5, û = (0.6, 0.8), l'·û = 0.6: f = -[2·4 + 0.5·0.6] û = -8.3 û.
    EXPECT_NEAR(f.x, -8.3 * 0.6, 1e-14);
    EXPECT_NEAR(f.y, -8.3 * 0.8, 1e-14);
    const Vec2 z = spring_force({0.0, 0.0}, {1.0, 1.0}, 2.0, 1.0, 0.5);
    EXPECT_EQ(z.x, 0.0);
    EXPECT_EQ(z.y, 0.0);
}

// Gravity f = m g gives the same acceleration to every mass; static circles feel nothing.
TEST(Gravity, SameAccelerationAnyMassStaticUnmoved) {
    World w(scene(R"(
[time]
h = 0.01
duration = 1.0
[[particles]]
pos = [1.0, 5.0]
mass = 0.001
[[particles]]
pos = [2.0, 5.0]
mass = 1000.0
[[particles]]
pos = [3.0, 5.0]
static = true
[forces.gravity]
g = [0.0, -10.0]
)"));
    for (int k = 0; k < 100; ++k) w.step();
    const auto x = w.positions();
    EXPECT_EQ(x[1], x[3]); // bit-identical: a = f/m is the same number for both
    EXPECT_NEAR(x[1], 5.0 - 0.5 * 10.0 * 1.0, 1e-12);
    EXPECT_EQ(x[5], 5.0);
    EXPECT_EQ(x[4], 3.0);
}

// Only declared forces: a scene without velocity-dependent forces gets no velocity at all.
TEST(Forces, VelocityNeededOnlyWhenDeclared) {
    ForceSet f;
    f.gravity = Vec2{0.0, -1.0};
    f.anchors.push_back({0, {}, 1.0, 0.0, 0.0});
    EXPECT_FALSE(f.needs_velocity());
    f.anchors[0].kd = 0.1;
    EXPECT_TRUE(f.needs_velocity());
    ForceSet g;
    g.viscosity = 0.1;
    EXPECT_TRUE(g.needs_velocity());
}

// Constant forces are worked out once (the solver copies them each step): only gravity and
// uniform winds qualify; every force that reads t, x or v must say so.
TEST(Forces, ConstantOnlyWhenNoForceChangesWithTimePositionOrVelocity) {
    ForceSet f;
    EXPECT_TRUE(f.constant());
    f.gravity = Vec2{0.0, -9.8};
    Wind uniform;
    uniform.field = WindField::uniform;
    f.winds.push_back(uniform);
    EXPECT_TRUE(f.constant());
    for (WindField field : {WindField::gust, WindField::shear}) {
        ForceSet g = f;
        g.winds.push_back(uniform);
        g.winds.back().field = field;
        EXPECT_FALSE(g.constant()) << name_of(field);
    }
    ForceSet drag = f, viscous = f, anchored = f, sprung = f;
    drag.drag = Drag{0.1, 2.0};
    viscous.viscosity = 0.1;
    anchored.anchors.push_back({0, {}, 1.0, 0.0, 0.0});
    sprung.springs.push_back({0, 1, 1.0, 0.0, 0.0});
    for (const ForceSet* g : {&drag, &viscous, &anchored, &sprung}) EXPECT_FALSE(g->constant());
}

} // namespace
} // namespace vbx
