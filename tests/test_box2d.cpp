// verletbox against Box2D 2.4.1 on the same scenes. Tolerances come from the methods: Box2D
// keeps circles b2_polygonRadius = 0.01 m off its edges and leaves up to b2_linearSlop =
// 0.005 m of overlap at rest; verletbox's relaxation has neither. Both are totally inelastic
// here (restitution 0; relaxation moves positions only).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <verletbox/scene_load.h>

#include "box2d_reference.h"
#include "compare.h"
#include "png_io.h"
#include "test_support.h"

namespace vbx {
namespace {

namespace fs = std::filesystem;

Scene shipped(const char* name) { return load_scene_file(test::scene_path(name)); }

constexpr double kSkin = 0.01, kSlop = 0.005, kFrame = 1.0 / 60.0;

TEST(Box2d, LimitsAreBox2dsOwn) {
    const Box2dLimits l = box2d_limits();
    EXPECT_NEAR(l.linear_slop, kSlop, 1e-9);
    EXPECT_NEAR(l.edge_skin, kSkin, 1e-9);
    EXPECT_NEAR(l.max_translation, 2.0, 1e-9);
}

// drop.toml: both land when free fall says and rest on the floor, Box2D on its skin.
TEST(Box2d, DropAgrees) {
    const Scene s = shipped("drop.toml");
    const CompareResult r = compare_scene(s, {});
    EXPECT_EQ(r.final_y_verletbox[0], 0.5);
    // Box2D rests between r (all skin eaten by slop) and r + skin.
    EXPECT_GE(r.final_y_box2d[0], 0.5);
    EXPECT_LE(r.final_y_box2d[0], 0.5 + kSkin);
    // Touching within 0.02 m of the floor after falling 4.5 - 0.02 m: t = sqrt(2 · 4.48 / 10).
    const double t_touch = std::sqrt(2.0 * 4.48 / 10.0);
    EXPECT_NEAR(r.verletbox.first_contact, t_touch, kFrame);
    EXPECT_NEAR(r.box2d.first_contact, t_touch, kFrame);
    EXPECT_LT(r.verletbox.kinetic_per_circle, 1e-12);
    EXPECT_LT(r.box2d.kinetic_per_circle, 1e-6);
}

// head_on.toml: both stop (no bounce), touching: Box2D up to its slop deep.
TEST(Box2d, HeadOnAgrees) {
    const CompareResult r = compare_scene(shipped("head_on.toml"), {});
    EXPECT_LT(r.verletbox.kinetic_per_circle, 1e-12);
    EXPECT_LT(r.box2d.kinetic_per_circle, 1e-6);
    EXPECT_NEAR(r.verletbox.first_contact, r.box2d.first_contact, kFrame);
    EXPECT_EQ(r.verletbox.overlaps.max_overlap, 0.0);
    EXPECT_LE(r.box2d.overlaps.max_overlap, kSlop + 1e-4);
    for (double e : r.final_error) EXPECT_LE(e, kSlop); // each circle within the slop of the other engine
}

// wall.toml: thrown against the wall, both end in the same corner, Box2D on its skin.
TEST(Box2d, WallAgrees) {
    const CompareResult r = compare_scene(shipped("wall.toml"), {});
    EXPECT_LE(r.final_error[0], std::sqrt(2.0) * kSkin);
    EXPECT_NEAR(r.verletbox.first_contact, r.box2d.first_contact, kFrame);
}

// A 400-circle pile: the two engines pack it alike. Centre-of-mass heights within 2 %,
// contacts per circle within 15 % (packing); the overlaps are reported side by side.
TEST(Box2d, SmallPileStatisticsAgree) {
    Scene s = shipped("pile_400.toml");
    s.duration = 8.0;
    CompareOptions o;
    o.threads = 2;
    const CompareResult r = compare_scene(s, o);
    EXPECT_NEAR(r.verletbox.com_height, r.box2d.com_height, 0.02 * r.box2d.com_height);
    const double cv = static_cast<double>(r.verletbox.overlaps.contacts),
                 cb = static_cast<double>(r.box2d.overlaps.contacts);
    EXPECT_NEAR(cv, cb, 0.15 * cb);
    std::printf("pile400: mean overlap verletbox %.4g m, Box2D %.4g m; max %.4g m vs %.4g m\n",
                r.verletbox.overlaps.mean_overlap, r.box2d.overlaps.mean_overlap, r.verletbox.overlaps.max_overlap,
                r.box2d.overlaps.max_overlap);
}

// Forces besides gravity reach Box2D through verletbox's force code: viscosity f = -c v slows a
// circle as e^{-ct/m} in both (Box2D's semi-implicit Euler at 60 Hz: error ~ (c/m) h / 2 = 0.4 %).
TEST(Box2d, ViscosityAppliedToBodies) {
    const Scene s = load_scene_string(R"(
[world]
width = 40.0
height = 10.0
[time]
fps = 60
duration = 2.0
[integrator]
method = "verlet-pc"
[[particles]]
pos = [2.0, 5.0]
vel = [10.0, 0.0]
mass = 2.0
radius = 0.5
[forces.viscosity]
c = 1.0
[collisions]
)",
                                      "visc.toml");
    Box2dWorld b2(s);
    for (int f = 0; f < 120; ++f) b2.step_frame();
    EXPECT_NEAR(b2.velocities()[0], 10.0 * std::exp(-0.5 * 2.0), 0.01 * 10.0 * std::exp(-1.0));
}

// [box2d] continuous = false turns Box2D's time-of-impact solver off (it dominates Box2D's time
// on tall piles); a slow drop still lands on the floor's skin.
TEST(Box2d, ContinuousCollisionKey) {
    Scene s = shipped("drop.toml");
    EXPECT_TRUE(s.box2d.continuous);
    const Scene off = load_scene_string(R"(
[time]
fps = 60
duration = 2.0
[[particles]]
pos = [2.0, 5.0]
radius = 0.5
[forces.gravity]
g = [0.0, -10.0]
[collisions]
[box2d]
continuous = false
velocity_iterations = 6
)",
                                        "cc.toml");
    EXPECT_FALSE(off.box2d.continuous);
    EXPECT_EQ(off.box2d.velocity_iterations, 6);
    const CompareResult r = compare_scene(off, {});
    EXPECT_GE(r.final_y_box2d[0], 0.5);
    EXPECT_LE(r.final_y_box2d[0], 0.5 + kSkin);
}

// Without collisions Box2D checks the forces and the integration: on projectile.toml its
// semi-implicit Euler step (v first, then x with the new v) at h = 1/20 s lands exactly
// g h t / 2 below the closed form, where Verlet with the second-order start is exact.
TEST(Box2d, ProjectileShowsSemiImplicitEulerError) {
    const Scene s = shipped("projectile.toml");
    const CompareResult r = compare_scene(s, {});
    const double t = 2.0, g = 9.81, h = s.frame_interval();
    const double exact = 1.0 + 10.0 * t - 0.5 * g * t * t;
    EXPECT_NEAR(r.final_y_verletbox[0], exact, 1e-9);
    EXPECT_NEAR(r.final_y_box2d[0], exact - 0.5 * g * h * t, 1e-4); // Box2D computes in float
}

TEST(Box2d, RefusesScenesItCannotRepresent) {
    const Scene pendulum = shipped("pendulum_90.toml");
    EXPECT_NE(box2d_unsupported(pendulum).find("1-DOF angle system"), std::string::npos);
    EXPECT_THROW(compare_scene(pendulum, {}), std::invalid_argument);
    EXPECT_TRUE(box2d_unsupported(shipped("spring.toml")).empty()); // bodies with forces, no collisions
}

// compare says when Box2D's own step cannot run the scene: a spring with ω = 200 rad/s at
// Box2D's 60 Hz step is hω = 3.3, past semi-implicit Euler's limit of 2, so its energy grows
// (the closed-form amplification of that map is > 1 there); verletbox at 40 substeps
// (hω = 0.083) keeps it. With [box2d] substeps = 20 (hω = 0.17) the warning goes, and Box2D's
// energy, averaged over the last second, stays within 10 % of the start (its first-order
// symplectic step swings it by about hω/2 = 8 % and back, bounded).
TEST(Box2d, CompareWarnsWhenBox2dsStepIsPastItsLimit) {
    auto scene = [](int box2d_substeps) {
        return load_scene_string(R"(
[world]
width = 4.0
height = 4.0
[time]
fps = 60
substeps = 40
duration = 1.0
[integrator]
method = "verlet"
[[particles]]
pos = [2.0, 2.1]
mass = 1.0
[[forces.anchor]]
particle = 0
anchor = [2.0, 2.0]
ks = 40000.0
rest = 0.0
[box2d]
substeps = )" + std::to_string(box2d_substeps) +
                                     "\n",
                                 "stiff.toml");
    };
    const Scene stiff = scene(1);
    const auto advice = box2d_advisories(stiff);
    ASSERT_FALSE(advice.empty());
    EXPECT_TRUE(advice[0].warning) << advice[0].text;
    EXPECT_NE(advice[0].text.find("h*omega = 3.33"), std::string::npos) << advice[0].text;
    const CompareResult r = compare_scene(stiff, {});
    EXPECT_GT(r.box2d.energy_last_s_mean, 100.0 * r.box2d.energy_initial);
    EXPECT_NEAR(r.verletbox.energy_final, r.verletbox.energy_initial, 0.01 * r.verletbox.energy_initial);
    const std::string table = compare_table(stiff, r);
    EXPECT_EQ(table.rfind("WARNING: Box2D: stiffest spring", 0), 0u) << table;
    const std::size_t row = table.find("| total energy");
    ASSERT_NE(row, std::string::npos);
    const std::string line = table.substr(row, table.find('\n', row) - row);
    EXPECT_EQ(line.find("GREW"), line.rfind("GREW")) << line; // once: Box2D's column only
    EXPECT_GT(line.find("GREW"), line.find(" | ", line.find(" | ") + 3)) << line;

    const Scene fine = scene(20);
    EXPECT_FALSE(box2d_advisories(fine)[0].warning);
    const CompareResult f = compare_scene(fine, {});
    EXPECT_LT(f.box2d.energy_last_s_mean, 1.1 * f.box2d.energy_initial);
    EXPECT_EQ(compare_table(fine, f).find("GREW"), std::string::npos);
}

// compare's frames: three labelled panels with dividers. At t = 0 both engines hold the same
// state, so the overlay panel is all "both" (white) where there are circles and has no orange
// or blue pixel; its white area equals the circles' area in the verletbox panel.
TEST(Box2d, CompareFramesAreLabelledWithAnOverlay) {
    const fs::path dir = fs::path(testing::TempDir()) / "cmp_frames";
    fs::remove_all(dir);
    Scene s = load_scene_file(test::scene_path("head_on.toml"));
    CompareOptions o;
    o.frames = 1;
    o.out_dir = dir.string();
    compare_scene(s, o);
    std::vector<std::uint8_t> rgba;
    int w = 0, h = 0;
    std::string error;
    ASSERT_TRUE(read_png((dir / "frame_000000.png").string(), rgba, w, h, error)) << error;
    const RenderDef rd = s.render.value_or(RenderDef{});
    ASSERT_EQ(w, 3 * rd.width + 4);
    ASSERT_EQ(h, rd.height + 24);
    auto px = [&](int x, int y) {
        const std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(y) * w + x)];
        return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
    };
    for (int y = 0; y < h; ++y) { // the dividers
        EXPECT_EQ(px(rd.width, y), 0x8c8c8cu);
        EXPECT_EQ(px(2 * rd.width + 3, y), 0x8c8c8cu);
    }
    int text[3] = {0, 0, 0}; // label pixels in each panel's bar
    for (int panel = 0; panel < 3; ++panel)
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < rd.width; ++x) text[panel] += px(panel * (rd.width + 2) + x, y) != 0;
    for (int n : text) EXPECT_GT(n, 100);
    std::size_t circle = 0, both = 0, alone = 0;
    for (int y = 24; y < h; ++y)
        for (int x = 0; x < rd.width; ++x) {
            circle += px(x, y) != rd.background;
            const std::uint32_t o_px = px(2 * (rd.width + 2) + x, y);
            both += o_px == 0xebebebu;
            alone += o_px == 0xff9628u || o_px == 0x3c8cffu;
        }
    EXPECT_GT(circle, 500u);
    EXPECT_EQ(both, circle);
    EXPECT_EQ(alone, 0u);
}

} // namespace
} // namespace vbx
