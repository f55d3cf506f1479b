// Contact physics (docs/physics.md "Contacts"): no energy from overlap, momentum kept, restitution and
// friction against closed forms, and what the passivity of a contact means on every shipped
// scene. Each bound is stated with its reason next to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "advisories.h"
#include "box2d_reference.h"
#include "simulation.h"
#include "test_support.h"

namespace vbx {
namespace {

Scene shipped(const std::string& name) { return load_scene_file(test::scene_path(name)); }

// The scene with the impulse pass warm-started (`warm_start`) or not, where the scene allows it.
Scene warm_started(Scene s, bool on = true) {
    const CollisionDef& c = *s.collisions;
    if (c.mode == RelaxMode::gauss_seidel && c.broad_phase == BroadPhase::grid &&
        c.response == ContactResponse::velocity)
        s.collisions->warm_start = on;
    return s;
}

double momentum_x(World& w) {
    const auto v = w.velocities();
    double p = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) p += w.masses()[i] * v[2 * i];
    return p;
}

// Two circles placed 0.25 m into each other at rest (r = 0.5 and 0.7, m = 1 and 3), no
// gravity: they start touching and stay at rest. (With the slides' response they flew apart
// with 316 J after one step.) Bound 1e-12 J: rounding of positions near 5 m.
TEST(Contacts, OverlapAtRestGivesNoEnergy) {
    Scene s = load_scene_string("[world]\nwidth = 10.0\nheight = 10.0\n[time]\nfps = 60\nduration = 1.0\n"
                                "[[particles]]\npos = [4.0, 5.0]\nradius = 0.5\nmass = 1.0\n"
                                "[[particles]]\npos = [4.95, 5.0]\nradius = 0.7\nmass = 3.0\n[collisions]\n",
                                "pair.toml");
    World w(s);
    w.step();
    const auto x = w.positions();
    EXPECT_NEAR(std::hypot(x[2] - x[0], x[3] - x[1]), 1.2, 1e-12); // touching
    EXPECT_LE(w.kinetic_energy(), 1e-12);
    // Momentum-weighted centre unmoved by the separation (mass split): 1·4 + 3·4.95.
    EXPECT_NEAR(1.0 * x[0] + 3.0 * x[2], 4.0 + 3.0 * 4.95, 1e-12);
    // The slides' response turns the push into speed: the measured 316 J.
    s.collisions->response = ContactResponse::positions;
    World slides(s);
    slides.step();
    EXPECT_GT(slides.kinetic_energy(), 100.0);
}

// A motionless 20 × 20 block, circles 0.1 m into their neighbours, no gravity: after the first
// step the kinetic energy is ≤ 1e-9 J at h = 1/60 and 1/960 s, 1 and 8 passes.
TEST(Contacts, CompressedBlockGainsNoEnergy) {
    for (const char* fps : {"60", "960"})
        for (const char* passes : {"1", "8"}) {
            const std::string text =
                std::string("[world]\nwidth = 40.0\nheight = 40.0\n[time]\nfps = ") + fps +
                "\nsubsteps = 1\nduration = 1.0\n[[particles]]\nkind = \"grid\"\ncount = [20, 20]\n"
                "origin = [10.0, 10.0]\nspacing = [0.9, 0.9]\nradius = 0.5\n[collisions]\npasses = " +
                passes + "\n";
            World w(load_scene_string(text, "block.toml"));
            w.step();
            EXPECT_LE(w.kinetic_energy(), 1e-9) << "fps " << fps << ", passes " << passes;
            EXPECT_LE(w.overlap_stats().max_overlap, 1e-6) << "fps " << fps << ", passes " << passes;
        }
}

// Head-on, unequal masses (1 kg at +2 m/s, 4 kg at −1 m/s): total momentum (−2 kg·m/s) kept to
// 1e-12 relative for e = 0, 0.5 and 1, and the closed form of a 1D impact with restitution e:
// v₁' = (m₁v₁ + m₂v₂ + m₂e(v₂ − v₁))/(m₁ + m₂), v₂' likewise.
TEST(Contacts, HeadOnKeepsMomentumAndMeetsRestitution) {
    for (const bool warm : {false, true})
        for (const double e : {0.0, 0.5, 1.0}) {
            const std::string text =
                "[world]\nwidth = 20.0\nheight = 4.0\n[time]\nfps = 60\nsubsteps = 8\nduration = 3.0\n"
                "[[particles]]\npos = [6.0, 2.0]\nvel = [2.0, 0.0]\nradius = 0.5\nmass = 1.0\n"
                "restitution = " +
                std::to_string(e) +
                "\n[[particles]]\npos = [10.0, 2.0]\nvel = [-1.0, 0.0]\nradius = 0.5\nmass = 4.0\n"
                "[collisions]\nwindow = false\n";
            const Scene s = warm_started(load_scene_string(text, "head_on.toml"), warm);
            World w(s);
            const double p0 = momentum_x(w);
            for (std::int64_t k = 0; k < s.steps(); ++k) {
                w.step();
                ASSERT_NEAR(momentum_x(w), p0, 1e-12 * std::abs(p0)) << "e " << e << " step " << k;
            }
            const double m1 = 1, m2 = 4, v1 = 2, v2 = -1;
            const double v1e = (m1 * v1 + m2 * v2 + m2 * e * (v2 - v1)) / (m1 + m2);
            const double v2e = (m1 * v1 + m2 * v2 + m1 * e * (v1 - v2)) / (m1 + m2);
            EXPECT_NEAR(w.velocities()[0], v1e, 1e-9) << e << (warm ? ", warm-started" : "");
            EXPECT_NEAR(w.velocities()[2], v2e, 1e-9) << e << (warm ? ", warm-started" : "");
        }
}

// 400 circles, no walls, no gravity, random speeds, every circle colliding: momentum kept to
// 1e-9 of Σ m|v| over 2 s (rounding of sums over 400 circles and many contacts).
TEST(Contacts, PileWithoutWallsKeepsMomentum) {
    for (const bool warm : {false, true}) {
        const Scene s = warm_started(
            load_scene_string("[world]\nwidth = 30.0\nheight = 30.0\n[time]\nfps = 60\nsubsteps = 8\nduration = 2.0\n"
                              "[[particles]]\nkind = \"grid\"\ncount = [20, 20]\norigin = [5.0, 5.0]\nspacing = [1.05, "
                              "1.05]\njitter = 0.02\n"
                              "radius = 0.5\nmass = 2.0\nvel = [0.3, -0.2]\n[[particles]]\npos = [2.0, 15.0]\nvel = "
                              "[6.0, 0.5]\nmass = 5.0\n"
                              "radius = 0.8\nrestitution = 0.5\n[collisions]\nwindow = false\n",
                              "cloud.toml"),
            warm);
        World w(s);
        auto momentum = [&](double& scale) {
            const auto v = w.velocities();
            double px = 0.0, py = 0.0;
            scale = 0.0;
            for (std::size_t i = 0; i < w.size(); ++i) {
                px += w.masses()[i] * v[2 * i], py += w.masses()[i] * v[2 * i + 1];
                scale += w.masses()[i] * std::hypot(v[2 * i], v[2 * i + 1]);
            }
            return std::pair{px, py};
        };
        double scale = 0.0;
        const auto [px0, py0] = momentum(scale);
        std::size_t most_contacts = 0;
        for (std::int64_t k = 0; k < s.steps(); ++k) {
            w.step();
            if (k % 60 == 0) most_contacts = std::max(most_contacts, w.overlap_stats().contacts);
        }
        double unused = 0.0;
        const auto [px, py] = momentum(unused);
        EXPECT_NEAR(px, px0, 1e-9 * scale) << warm;
        EXPECT_NEAR(py, py0, 1e-9 * scale) << warm;
        EXPECT_GT(most_contacts, 20u); // they did collide (57 at the busiest sampled step)
    }
}

// The heights of successive apexes of a ball dropped on the floor (centre above its resting
// height): each is e² of the last. 16 substeps per frame; a contact step ends with the ball
// at the floor rather than up to v·h above it (the time of impact inside a step is not
// modelled), which loses at most m g v h per bounce: 0.2 % of a 5 m drop here.
std::vector<double> apexes(double e, double duration, bool warm = false) {
    Scene s = warm_started(shipped("bounce.toml"), warm);
    s.particles[0].restitution = e;
    s.duration = duration;
    World w(s);
    std::vector<double> out;
    double y0 = 0.0, y1 = w.positions()[1];
    for (std::int64_t k = 0; k < s.steps(); ++k) {
        w.step();
        const double y2 = w.positions()[1];
        if (k > 0 && y1 > y0 && y1 >= y2 && y1 - 0.25 > 0.05) out.push_back(y1 - 0.25);
        y0 = y1, y1 = y2;
    }
    return out;
}

TEST(Contacts, BounceApexesFallByRestitutionSquared) {
    for (const bool warm : {false, true}) {
        for (const double e : {0.5, 0.8, 1.0}) {
            const std::vector<double> a = apexes(e, 8.0, warm);
            ASSERT_GE(a.size(), e == 0.5 ? 2u : 4u) << e; // until the impact speed is below 1 m/s
            EXPECT_NEAR(a[0] / 4.75, e * e, 0.02 * e * e) << e << ", warm " << warm;
            for (std::size_t i = 1; i < a.size() && a[i] > 0.2; ++i)
                EXPECT_NEAR(a[i] / a[i - 1], e * e, 0.02 * e * e) << e << ", warm " << warm;
        }
        // e = 1: ten bounces, every apex within 1 % of the drop height.
        const std::vector<double> a = apexes(1.0, 10 * 2.0 * std::sqrt(2.0 * 4.75 / 10.0) + 0.5, warm);
        ASSERT_GE(a.size(), 10u);
        for (std::size_t i = 0; i < 10; ++i)
            EXPECT_NEAR(a[i], 4.75, 0.01 * 4.75) << "bounce " << i << ", warm " << warm;
    }
}

// A racked break with e = 1, μ = 0, until a ball first reaches a cushion. Each bounce is a
// pairwise elastic collision (the cue's ball meets the two behind it in one step, one after the
// other), and each of those keeps kinetic energy exactly; what is lost is lost only where an
// approach is slower than the restitution threshold (below it a contact is inelastic, by
// design). So: with the default threshold (1 m/s, fast for 3 cm balls), energy is never gained
// (1e-9 relative: rounding) and is kept within 1 %, the goal (measured: 0.60 % lost); with the
// threshold at 0, every approach bounces and energy is kept to 1e-9 (measured: 8e-13).
double lowest_energy_of_elastic_break(double threshold, int& steps_in_contact) {
    Scene s = shipped("billiards.toml");
    for (ParticleDef& p : s.particles) p.restitution = 1.0;
    s.collisions->restitution_threshold = threshold;
    World w(s);
    const double e0 = w.kinetic_energy();
    double lowest = e0;
    steps_in_contact = 0;
    for (std::int64_t k = 0; k < s.steps(); ++k) {
        w.step();
        const auto x = w.positions();
        bool at_wall = false;
        for (std::size_t i = 0; i < w.size(); ++i)
            at_wall |= x[2 * i] < 0.031 || x[2 * i] > s.width - 0.031 || x[2 * i + 1] < 0.031 ||
                       x[2 * i + 1] > s.height - 0.031;
        if (at_wall) break;
        const double e = w.kinetic_energy();
        EXPECT_LE(e, e0 * (1.0 + 1e-9)) << "step " << k;
        lowest = std::min(lowest, e);
        steps_in_contact += w.overlap_stats().contacts > 0;
    }
    return lowest / e0;
}

TEST(Contacts, ElasticBreakKeepsEnergyWithinOnePercent) {
    int contact_steps = 0;
    const double kept = lowest_energy_of_elastic_break(1.0, contact_steps);
    std::printf("e = 1 break, threshold 1 m/s: %.3g %% of the energy lost\n", 100.0 * (1.0 - kept));
    EXPECT_GT(contact_steps, 10); // the break happened before the first cushion
    EXPECT_GE(kept, 0.99);
}

TEST(Contacts, ElasticBreakBelowEveryApproachKeepsEnergyExactly) {
    int contact_steps = 0;
    const double kept = lowest_energy_of_elastic_break(0.0, contact_steps);
    EXPECT_GT(contact_steps, 10);
    EXPECT_NEAR(kept, 1.0, 1e-9);
}

// Newton's cradle: after the strike the last ball leaves with ≥ 95 % of the striker's speed,
// the striker and the middle balls keep < 5 %.
TEST(Contacts, CradlePassesTheStrikeAlong) {
    for (const bool warm : {false, true}) {
        Scene s = warm_started(shipped("cradle.toml"), warm);
        s.duration = 1.6; // the last ball has left, and not yet reached the right wall
        World w(s);
        for (std::int64_t k = 0; k < s.steps(); ++k) w.step();
        const auto v = w.velocities();
        EXPECT_GE(v[2 * 5], 0.95 * 2.0) << warm;
        for (int i = 0; i < 5; ++i) EXPECT_LT(std::abs(v[2 * i]), 0.05 * 2.0) << "ball " << i << ", warm " << warm;
    }
}

// Friction: a circle sliding at 5 m/s with μ = 0.3 decelerates at μg = 3 m/s² and stops after
// v²/(2μg) = 4.1667 m, both within 1 %; Box2D 2.4.1 (fixed rotation, the same μ) within 2 %.
// Warm-started, the floor's load is the impulse pass's, and so is the friction it bounds.
TEST(Contacts, SlidingCircleStopsWhereCoulombSays) {
    const Scene s = shipped("slide.toml");
    for (const bool warm : {false, true}) {
        World w(warm_started(s, warm));
        double stop_time = -1.0;
        for (std::int64_t k = 0; k < s.steps() && stop_time < 0.0; ++k) {
            w.step();
            if (w.velocities()[0] == 0.0) stop_time = w.time();
        }
        ASSERT_GT(stop_time, 0.0) << warm;
        EXPECT_NEAR(5.0 / stop_time, 3.0, 0.03) << warm;
        EXPECT_NEAR(w.positions()[0] - 1.0, 25.0 / 6.0, 0.01 * 25.0 / 6.0) << warm;
    }
    Box2dWorld b(s);
    for (int f = 0; f < 150; ++f) b.step_frame(); // 2.5 s: stopped
    EXPECT_NEAR(b.positions()[0] - 1.0, 25.0 / 6.0, 0.02 * 25.0 / 6.0);
}

// slope.toml: a floor tilted by 20° (tan 20° = 0.364). With μ = 0.5 static friction holds a
// ball at rest on it, and a ball perched on a static circle; with μ = 0.2 a ball slides at
// a = g (sin 20° − 0.2 cos 20°) from rest, x = a t²/2. With and without warm_start.
// Bounds: held balls 1e-9 m over 3 s (the hold is exact but for rounding near x = 13 m, about
// 1e-15 m a step over 1440 steps; before the slide friction takes away went back with it, they
// crept at g sin 20° h, 2.1 cm in 3 s); the slide within 0.1 % of the closed form (exact for
// constant acceleration but for the first step's offset, a h²/2, here 3e-6 of the distance);
// Box2D 2.4.1, fixed rotation, within 2 %.
TEST(Contacts, FrictionHoldsOnASlopeOrSlidesAsCoulombSays) {
    const Scene s = shipped("slope.toml");
    const double g = 10.0, theta = 20.0 * std::numbers::pi / 180.0;
    const double a = g * (std::sin(theta) - 0.2 * std::cos(theta));
    const double t = s.duration;
    for (const bool warm : {false, true}) {
        World w(warm_started(s, warm));
        const std::vector<double> x0(w.positions().begin(), w.positions().end());
        w.step(s.steps());
        ASSERT_NEAR(w.time(), t, 1e-9);
        for (const int held : {0, 3}) {
            EXPECT_LE(std::abs(w.positions()[2 * held] - x0[2 * held]), 1e-9) << held << " warm " << warm;
            EXPECT_LE(std::abs(w.positions()[2 * held + 1] - x0[2 * held + 1]), 1e-9) << held << " warm " << warm;
        }
        EXPECT_NEAR(w.positions()[2] - x0[2], 0.5 * a * t * t, 1e-3 * 0.5 * a * t * t) << warm;
        EXPECT_DOUBLE_EQ(w.positions()[3], x0[3]) << warm; // on the floor throughout
    }
    Box2dWorld b(s);
    const double b0 = b.positions()[2];
    for (int f = 0; f < 180; ++f) b.step_frame();
    EXPECT_NEAR(b.positions()[2] - b0, 0.5 * a * t * t, 0.02 * 0.5 * a * t * t);
    EXPECT_NEAR(b.positions()[0], 1.0, 0.02 * 0.25); // Box2D's hold, within 2 % of a radius
}

// A bounce rubs as Coulomb says. Two equal balls, no gravity: one at 3 m/s along x strikes the
// other, at rest, off-centre by half a radius (e = 1). At contact the normal from striker to
// struck is n = (√(1 − 0.25²), −0.25) and t = (0.25, √(1 − 0.25²)); the relative velocity has
// vₙ = −3 n_x and v_t = −0.75. The normal change is (1 + e)|vₙ|, and friction takes the
// tangential speed up to μ(1 + e)|vₙ| = μ · 5.81: all of it at μ = 0.5 (the balls stick along
// t), 0.58 m/s of it at μ = 0.1 (they slip), none at μ = 0. Equal masses share each change
// half and half, so the struck ball leaves with ½((1 + e)|vₙ| n + Δv_t t) and the striker
// with the rest of its 3 m/s. Bounds: 0.1 % of 3 m/s (the normal is the line of centres once
// the push has moved them apart, found up to 3 m/s × h = 6 mm deep, which turns it by up to
// 0.1°; measured 3.5e-4 m/s off at most); Box2D 2.4.1 (fixed rotation, the same e and μ)
// within 2 % of 3 m/s. The kinetic energy never rises (4.5 J before). Before friction went
// into ṽ here, a bounced pair kept none of it: μ = 0.5 left as μ = 0 does, 0.36 m/s off.
TEST(Contacts, ABounceRubsAsCoulombSays) {
    auto scene = [](double mu) {
        char toml[1024];
        std::snprintf(toml, sizeof toml,
                      "name = 'oblique'\n[world]\nwidth = 20.0\nheight = 20.0\n[time]\nfps = 60\nsubsteps = 8\n"
                      "duration = 1.0\n[[particles]]\npos = [10.0, 10.0]\nradius = 0.5\nrestitution = 1.0\n"
                      "friction = %g\n[[particles]]\npos = [7.0, 10.25]\nvel = [3.0, 0.0]\nradius = 0.5\n"
                      "restitution = 1.0\nfriction = %g\n[collisions]\nwindow = false\n",
                      mu, mu);
        return load_scene_string(toml, "oblique");
    };
    const double nx = std::sqrt(1.0 - 0.25 * 0.25), ny = -0.25, tx = 0.25, ty = nx;
    const double vn = -3.0 * nx, vt = -0.75;
    for (const double mu : {0.0, 0.1, 0.5}) {
        const double dvn = -2.0 * vn, dvt = std::clamp(-vt, -mu * dvn, mu * dvn);
        const double struck[2] = {0.5 * (dvn * nx + dvt * tx), 0.5 * (dvn * ny + dvt * ty)};
        const double striker[2] = {3.0 - struck[0], -struck[1]};
        const Scene s = scene(mu);
        for (const bool warm : {false, true}) {
            World w(warm_started(s, warm));
            double most = w.kinetic_energy();
            for (std::int64_t k = 0; k < s.steps(); ++k) {
                w.step();
                most = std::max(most, w.kinetic_energy());
            }
            const auto v = w.velocities();
            for (int c = 0; c < 2; ++c) {
                EXPECT_NEAR(v[c], struck[c], 0.003) << "mu " << mu << " warm " << warm << " axis " << c;
                EXPECT_NEAR(v[2 + c], striker[c], 0.003) << "mu " << mu << " warm " << warm << " axis " << c;
            }
            EXPECT_LE(most, 4.5 * (1.0 + 1e-12)) << "mu " << mu << " warm " << warm;
        }
        Box2dWorld b(s);
        for (int f = 0; f < 60; ++f) b.step_frame();
        const auto bv = b.velocities();
        for (int c = 0; c < 2; ++c) {
            EXPECT_NEAR(bv[c], struck[c], 0.06) << "Box2D, mu " << mu << " axis " << c;
            EXPECT_NEAR(bv[2 + c], striker[c], 0.06) << "Box2D, mu " << mu << " axis " << c;
        }
    }
}

// Passivity: on every shipped scene with collisions and no wind (as it is, warm-started, and with
// 3 velocity sweeps), the total energy (kinetic + gravity + springs) never rises above its
// start at any frame (over at most 4 s) by more than
// the reading's own error: the velocity reported with collisions is the first-order
// (x − x_prev)/h, the velocity half a step back, so the kinetic energy read off it differs
// from the energy at t by up to m |v| |g| h/2 a circle; the bound is twice the sum of that,
// with |v| ≤ √(v₀² + 2|g|H). Left out: hard_outside.toml, whose circle wider than the window
// is held in an overlap no position can remove (no state meets all its constraints).
void expect_never_gains_energy(Scene s, const std::string& name) {
    s.duration = std::min(s.duration, 4.0);
    World w(s);
    const double e0 = w.kinetic_energy() + w.potential_energy();
    const double g = s.forces.gravity ? std::hypot(s.forces.gravity->x, s.forces.gravity->y) : 0.0;
    double bound = 1e-12 * (std::abs(e0) + 1.0);
    for (const ParticleDef& p : s.particles)
        if (!p.fixed) bound += p.mass * std::sqrt(dot(p.velocity, p.velocity) + 2.0 * g * s.height) * g * s.h;
    double worst = -1e300;
    for (std::int64_t k = 1; k <= s.steps(); ++k) {
        w.step();
        if (k % s.substeps) continue;
        worst = std::max(worst, w.kinetic_energy() + w.potential_energy() - e0);
    }
    EXPECT_LE(worst, bound) << name << ": E0 = " << e0;
}

TEST(Contacts, ShippedScenesNeverGainEnergy) {
    int checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(VERLETBOX_SCENES_DIR)) {
        Scene s = load_scene_file(entry.path().string());
        if (!s.collisions || !s.forces.winds.empty() || s.particles.size() > 5000) continue;
        if (entry.path().filename() == "hard_outside.toml") continue;
        expect_never_gains_energy(warm_started(s, false), entry.path().filename().string());
        expect_never_gains_energy(warm_started(s, true), entry.path().filename().string() + ", warm-started");
        Scene one = s; // the default is 2 sweeps; one sweep keeps no rows for later sweeps
        one.collisions->velocity_sweeps = 1;
        expect_never_gains_energy(one, entry.path().filename().string() + ", 1 velocity sweep");
        ++checked;
    }
    EXPECT_GE(checked, 15);
}

// The same for a dense elastic pile: pile_5k with restitution 1 for every circle, landing.
// Each bounce here meets several others in one step and the walls are bounced off too; a wall's
// bounce once did not reach ṽ, and the bounce settling then added 0.26 MJ to its 3.0 MJ by 4 s
// (bouncy_column.toml, in the test above, went from 2.4 to 170 kJ).
TEST(Contacts, ElasticPileNeverGainsEnergy) {
    Scene s = shipped("pile_5k.toml");
    for (ParticleDef& p : s.particles) p.restitution = 1.0;
    expect_never_gains_energy(s, "pile_5k with restitution 1");
    expect_never_gains_energy(warm_started(s), "pile_5k with restitution 1, warm-started");
}

// Bounces and friction move positions in the velocity pass (a bounce off a wall mirrors the depth
// it was predicted to reach; friction takes back the slide of the speed it removed); every
// circle must still end each step inside the window, centre within [r, size - r], as the clamp
// left it. Two ways out before: in a column 3.2 m wide, balls 3 m across with e = 1 bounced
// off one wall by more than the 0.2 m of room to the other and ended 1.7 m past it (found by
// fuzz_step); in pile_5k with e = 0.5 and μ = 0.3, 8,141 circle-steps of 1.5 s ended past a
// wall, by up to 2.8 mm, after friction's slides at the pairs. The bound is exact: the clamp
// writes r and size - r themselves.
TEST(Contacts, BouncesAndFrictionKeepCirclesInsideTheWindow) {
    const Scene column = load_scene_string( // fuzz_step's finding, cleaned: two columns of 20 jammed into one
        "[world]\nwidth = 3.2\nheight = 40.0\n[time]\nfps = 60\nsubsteps = 8\nduration = 1.0\n"
        "[[particles]]\nkind = 'grid'\norigin = [0.6, 0.7]\nspacing = [1.4, 1.2]\ncount = [2, 20]\njitter = 0.05\n"
        "seed = 1\nradius = 1.5\nrestitution = 1.0\n[forces.gravity]\ng = [0.0, -10.0]\n[collisions]\n",
        "column.toml");
    Scene rough = shipped("pile_5k.toml");
    for (ParticleDef& p : rough.particles) p.restitution = 0.5, p.friction = 0.3;
    rough.collisions->wall_restitution = 0.5;
    rough.collisions->wall_friction = 0.3;
    rough.collisions->restitution_threshold = 0.5;
    for (const auto& [s, seconds] : {std::pair{column, 1.0}, std::pair{rough, 1.5}}) {
        World w(s);
        std::int64_t outside = 0;
        for (std::int64_t k = 0; k < std::llround(seconds / s.h); ++k) {
            w.step();
            const auto x = w.positions();
            const auto r = w.radii();
            for (std::size_t i = 0; i < w.size(); ++i)
                outside += !(x[2 * i] >= r[i] && x[2 * i] <= s.width - r[i] && x[2 * i + 1] >= r[i] &&
                             x[2 * i + 1] <= s.height - r[i]);
        }
        EXPECT_EQ(outside, 0) << s.source << ": circle-steps that ended past a wall";
    }
}

// A pile that starts at rest, over its 10 s: the kinetic energy a circle, mean of the frames of
// the last second, and the largest distance any circle moved from its start.
struct RestFigures {
    double ke_per_circle = 0.0, moved = 0.0;
};

RestFigures rest_figures(const std::string& name, bool warm) {
    const Scene s = warm_started(shipped(name), warm);
    World w(s);
    const std::vector<double> x0(w.positions().begin(), w.positions().end());
    double ke_sum = 0.0;
    int frames = 0;
    for (std::int64_t k = 1; k <= s.steps(); ++k) {
        w.step();
        if (k % s.substeps == 0 && w.time() > s.duration - 1.0 - 1e-9) ke_sum += w.kinetic_energy(), ++frames;
    }
    RestFigures r;
    for (std::size_t i = 0; i < w.size(); ++i)
        r.moved =
            std::max(r.moved, std::hypot(w.positions()[2 * i] - x0[2 * i], w.positions()[2 * i + 1] - x0[2 * i + 1]));
    r.ke_per_circle = ke_sum / frames / static_cast<double>(w.size());
    std::printf("%s%s: kinetic energy a circle, mean of the last second %.3g J; largest move %.3g m\n", name.c_str(),
                warm ? "" : " without warm start", r.ke_per_circle, r.moved);
    return r;
}

// A hexagonal pyramid on a static base, exactly touching, under gravity: nothing jammed; and
// the same packing filling a box exactly ten diameters wide (rows of 10 and 9 from wall to
// wall): jammed. Both scenes declare warm_start: the contacts carry their weight from step to
// step, and the first passes are swept until they converge (kImpulseSettled). Both then stay
// at rest: the goal is at most 1e-9 J a circle over the last second and no circle moving more
// than 1e-6 m in 10 s; measured 0 J and 0 m (the state never changes). The bounds are the goals.
TEST(Contacts, RestingPilesStayAtRest) {
    for (const char* name : {"rest_pyramid.toml", "rest_hex.toml"}) {
        const RestFigures r = rest_figures(name, true);
        EXPECT_LE(r.ke_per_circle, 1e-9) << name;
        EXPECT_LE(r.moved, 1e-6) << name;
    }
}

// Without warm start, one Gauss–Seidel pass a substep holds each contact's load with an
// overlap of order g h²: the pyramid sinks into itself by 1.11 mm before it rests (7e-29 J a
// circle), and the jammed rows of rest_hex sink 0.91 mm and rest too (2.4e-26 J a circle).
// They used to keep jittering sideways, about 1e-3 m/s (3.5e-7 J a circle): circles centred on
// a cell boundary flipped the pass's order from step to step, which the grid's cell hysteresis
// (kCellHysteresis) ends. The rest is held to the goal of the warm-started piles (1e-9 J), and
// the sinking is pinned within 2× so that a change of the default contact shows
// (docs/physics.md "Contacts").
TEST(Contacts, WithoutWarmStartPilesSinkThenRest) {
    const RestFigures pyramid = rest_figures("rest_pyramid.toml", false);
    EXPECT_LE(pyramid.ke_per_circle, 1e-9);
    EXPECT_GT(pyramid.moved, 1.11e-3 / 2.0);
    EXPECT_LT(pyramid.moved, 1.11e-3 * 2.0);
    const RestFigures hex = rest_figures("rest_hex.toml", false);
    EXPECT_LE(hex.ke_per_circle, 1e-9);
    EXPECT_GT(hex.moved, 9.1e-4 / 2.0);
    EXPECT_LT(hex.moved, 9.1e-4 * 2.0);
}

// The impulse pass warm-starts the contacts the Gauss–Seidel pass lists on the grid; a scene
// that asks for it with another mode, broad phase or response is refused, naming the key.
TEST(Contacts, WarmStartNeedsTheListedContacts) {
    for (const char* other : {"mode = \"jacobi\"", "broad_phase = \"all-pairs\"", "response = \"positions\""}) {
        const std::string text = std::string("[time]\nh = 0.01\nduration = 1.0\n[[particles]]\npos = [1.0, "
                                             "1.0]\n[collisions]\nwarm_start = true\n") +
                                 other + "\n";
        try {
            load_scene_string(text, "warm.toml");
            ADD_FAILURE() << other << " was accepted";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("warm_start"), std::string::npos) << e.what();
        }
    }
}

// `check` warns about the equal split with unequal masses, with the momentum error of the worst
// pair (a contact between the lightest and the heaviest circle).
TEST(Contacts, CheckWarnsAboutEqualSplitWithUnequalMasses) {
    Scene s = load_scene_string("[time]\nh = 0.01\nduration = 1.0\n[[particles]]\npos = [1.0, 1.0]\nmass = 1.0\n"
                                "[[particles]]\npos = [3.0, 1.0]\nmass = 4.0\n[collisions]\nsplit = \"equal\"\n",
                                "split.toml");
    bool warned = false;
    for (const Advisory& a : advisories(s))
        if (a.warning && a.text.find("split = \"equal\"") != std::string::npos) {
            warned = true;
            EXPECT_NE(a.text.find("60 %"), std::string::npos) << a.text; // (4 − 1)/(4 + 1)
        }
    EXPECT_TRUE(warned);
    s.collisions->split = MassSplit::mass;
    for (const Advisory& a : advisories(s)) EXPECT_EQ(a.text.find("split"), std::string::npos) << a.text;
}

// `check` says what contacts do: the response, the scene's restitution and friction, and the
// velocity sweeps a step (two unless the scene says otherwise).
TEST(Contacts, CheckDescribesRestitutionAndFriction) {
    auto line = [](const Scene& s) {
        for (const std::string& l : describe(s))
            if (l.rfind("contacts:", 0) == 0) return l;
        return std::string();
    };
    EXPECT_NE(line(shipped("slide.toml")).find("friction 0.3 (walls 0.3)"), std::string::npos);
    EXPECT_NE(line(shipped("bounce.toml")).find("restitution 0.8 (walls 0, below 1 m/s none)"), std::string::npos);
    Scene slides = shipped("drop.toml");
    slides.collisions->response = ContactResponse::positions;
    EXPECT_NE(line(slides).find("response positions"), std::string::npos);
    Scene swept = shipped("drop.toml");
    EXPECT_NE(line(swept).find("; 2 velocity sweeps a step"), std::string::npos);
    swept.collisions->velocity_sweeps = 1;
    EXPECT_NE(line(swept).find("; 1 velocity sweep a step"), std::string::npos);
    swept.collisions->velocity_sweeps = 3;
    EXPECT_NE(line(swept).find("; 3 velocity sweeps a step"), std::string::npos);
}

} // namespace
} // namespace vbx
