// The particle world end to end: the slides' exercise 3 through the scene file, non-finite
// state stopping the run, and the stability advisories (determinism: test_determinism.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "advisories.h"
#include "simulation.h"
#include "test_support.h"

namespace vbx {
namespace {

// docs/commands.md (exercise 3) from the shipped scene: Euler, h = 0.1, launched up at 5 m/s under g = 10.
TEST(Exercise3, EulerStatesAtPointOneTwoThree) {
    World w(load_scene_file(test::scene_path("exercise3.toml")));
    const double x[] = {0.5, 0.9, 1.2}, v[] = {4.0, 3.0, 2.0};
    for (int k = 0; k < 3; ++k) {
        w.step();
        // Three additions of decimal fractions: within a few ulps of the decimal values.
        EXPECT_NEAR(w.positions()[1], x[k], 1e-15) << "t = " << w.time();
        EXPECT_NEAR(w.velocities()[1], v[k], 1e-15);
        // Exact solution 5t - 5t²: Euler is ahead by g h t / 2 = 0.5 t.
        const double t = 0.1 * (k + 1);
        EXPECT_NEAR(w.positions()[1] - (5.0 * t - 5.0 * t * t), 0.5 * t, 1e-15);
    }
    EXPECT_NEAR(w.time(), 0.3, 1e-15);
}

// A step far past the stability limit: the run stops with the step and the particle named.
TEST(World, NonFiniteStateStopsTheRun) {
    const Scene s = load_scene_string(R"(
[time]
h = 0.5
duration = 1000.0
[integrator]
method = "verlet"
[[particles]]
pos = [1.0, 1.0]
[[particles]]
pos = [2.0, 1.0]
[[forces.anchor]]
particle = 1
anchor = [0.0, 1.0]
ks = 10000.0
rest = 0.5
)",
                                      "unstable.toml");
    // hω = 0.5·100 = 50 ≫ 2: the advisories say so before the run starts.
    bool warned = false;
    for (const Advisory& a : advisories(s)) warned |= a.warning;
    EXPECT_TRUE(warned);
    try {
        run_scene(s, {});
        FAIL() << "an unstable run finished";
    } catch (const RunError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("particle 1"), std::string::npos) << msg;
        EXPECT_NE(msg.find("step "), std::string::npos) << msg;
    }
}

// Gershgorin's bound is exact for one anchor spring (ω² = ks/m) and for two equal masses on
// one spring (ω² = 2ks/m = ks/μ).
TEST(Advisories, StiffestOmega) {
    Scene s = load_scene_string(R"(
[time]
h = 0.01
duration = 1.0
[[particles]]
pos = [1.0, 1.0]
mass = 2.0
[[forces.anchor]]
particle = 0
anchor = [0.0, 1.0]
ks = 50.0
)",
                                "a.toml");
    EXPECT_DOUBLE_EQ(stiffest_omega(s), 5.0);
    s.forces.anchors.clear();
    s.particles.push_back(s.particles[0]);
    s.forces.springs.push_back({0, 1, 50.0, 1.0, 0.0});
    EXPECT_DOUBLE_EQ(stiffest_omega(s), std::sqrt(2.0 * 50.0 / 2.0));
    // hω = 0.05: no warning for verlet; euler warns only once the energy growth is material.
    for (const Advisory& a : advisories(s)) EXPECT_FALSE(a.warning) << a.text;
}

// hω ≥ 2 for the stiffest spring is warned for Verlet; below it is not.
TEST(Advisories, WarnsAtStabilityLimit) {
    auto scene_with_h = [](double h) {
        return load_scene_string("[time]\nh = " + std::to_string(h) + R"(
duration = 10.0
[[particles]]
pos = [1.0, 1.0]
[[forces.anchor]]
particle = 0
anchor = [0.0, 1.0]
ks = 100.0
)",
                                 "a.toml");
    };
    auto warns = [](const Scene& s) {
        bool w = false;
        for (const Advisory& a : advisories(s)) w |= a.warning;
        return w;
    };
    EXPECT_FALSE(warns(scene_with_h(0.199))); // hω = 1.99
    EXPECT_TRUE(warns(scene_with_h(0.201)));  // hω = 2.01
}

TEST(Summary, JsonHasTheDocumentedKeys) {
    const RunSummary r = run_scene(load_scene_file(test::scene_path("pendulum_10.toml")), {});
    const std::string j = summary_json(r);
    for (const char* key : {"\"steps\"", "\"final_time\"", "\"state_hash\"", "\"energy_initial\"", "\"energy_final\"",
                            "\"period_numeric\"", "\"period_exact\"", "\"period_small_angle\""})
        EXPECT_NE(j.find(key), std::string::npos) << key;
}

// check catches scenes that cannot work: more circle area than the densest packing allows
// (3,000 circles of r = 0.1 m, 94 m², in a 16 m² box), and circles placed overlapping, with
// the count and the deepest pair measured against a hand-placed truth.
TEST(Advisories, DensityAndInitialOverlaps) {
    auto warnings_with = [](const Scene& s, const std::string& word) {
        std::vector<std::string> out;
        for (const Advisory& a : advisories(s))
            if (a.text.find(word) != std::string::npos) out.push_back((a.warning ? "W " : "- ") + a.text);
        return out;
    };
    const Scene dense = load_scene_string(R"(
[world]
width = 4.0
height = 4.0
[time]
h = 0.01
duration = 1.0
[[particles]]
kind = "random"
min = [0.1, 0.1]
max = [3.9, 3.9]
count = 3000
radius = 0.1
[collisions]
)",
                                          "dense.toml");
    const auto packing = warnings_with(dense, "packing");
    ASSERT_EQ(packing.size(), 1u);
    EXPECT_EQ(packing[0].rfind("W ", 0), 0u) << packing[0];
    EXPECT_NE(packing[0].find("589 %"), std::string::npos) << packing[0]; // 3000 π 0.01 / 16
    EXPECT_FALSE(warnings_with(dense, "overlaps at t = 0").empty());

    // Three circles: 0 and 1 overlap by 0.1 m (centres 0.9 apart, radii 0.5), 2 is clear.
    const Scene three = load_scene_string(R"(
[time]
h = 0.01
duration = 1.0
[[particles]]
pos = [2.0, 2.0]
radius = 0.5
[[particles]]
pos = [2.9, 2.0]
radius = 0.5
[[particles]]
pos = [6.0, 6.0]
radius = 0.5
[collisions]
)",
                                          "three.toml");
    const InitialOverlaps o = initial_overlaps(three);
    EXPECT_EQ(o.pairs, 1u);
    EXPECT_NEAR(o.worst, 0.1, 1e-12);
    EXPECT_NEAR(o.worst_fraction, 0.2, 1e-12);
    EXPECT_EQ(o.a, 0u);
    EXPECT_EQ(o.b, 1u);
    EXPECT_EQ(warnings_with(three, "packing")[0].rfind("- ", 0), 0u); // 0.79 m² of 100 m²: fine

    // 10,000 circles on one point: 5e7 overlapping pairs. The count stops at kMaxOverlapTests
    // pair tests and says it is a lower bound ("at least").
    Scene heap = three;
    heap.particles.assign(10'000, heap.particles[0]);
    const InitialOverlaps many = initial_overlaps(heap);
    EXPECT_FALSE(many.complete);
    EXPECT_GE(many.pairs, kMaxOverlapTests - 10'000);
    EXPECT_LE(many.pairs, kMaxOverlapTests + 10'000);
    EXPECT_NE(warnings_with(heap, "overlaps at t = 0")[0].find("at least"), std::string::npos);

    // Tiny circles far out (cell coordinates past int64 before clamping): counted, not UB.
    Scene far = three;
    for (ParticleDef& p : far.particles) p.radius = 1e-12, p.position.x += 1e9 - 10.0;
    far.particles[1].position = far.particles[0].position;
    EXPECT_EQ(initial_overlaps(far).pairs, 1u);

    // Exactly touching (the hexagonal rest piles) and a loose lattice: no overlap reported.
    for (const char* name : {"rest_hex.toml", "rest_pyramid.toml", "pile_5k.toml"}) {
        const Scene s = load_scene_file(test::scene_path(name));
        EXPECT_EQ(initial_overlaps(s).pairs, 0u) << name;
        EXPECT_TRUE(warnings_with(s, "overlaps at t = 0").empty()) << name;
    }
}

} // namespace
} // namespace vbx
