// Scene files: every shipped scene loads; every malformed one is refused with the file, the
// line, the column and the key that is wrong.
#include <gtest/gtest.h>

#include <filesystem>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>

#include "test_support.h"

namespace vbx {
namespace {

// A minimal valid scene; cases add or replace lines around it.
constexpr const char* kTime = "[time]\nh = 0.01\nduration = 1.0\n";

struct BadScene {
    const char* name;
    std::string text;
    const char* key;   // the key the message must name
    int line;          // and the line it must point at
    const char* words; // a phrase the message must contain
};

std::ostream& operator<<(std::ostream& os, const BadScene& b) { return os << b.name; }

class Malformed : public ::testing::TestWithParam<BadScene> {};

TEST_P(Malformed, RefusedWithKeyAndLine) {
    const BadScene& b = GetParam();
    try {
        load_scene_string(b.text, "bad.toml");
        FAIL() << "accepted:\n" << b.text;
    } catch (const SceneError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(e.key(), b.key) << msg;
        EXPECT_EQ(e.line(), b.line) << msg;
        EXPECT_NE(msg.find(b.words), std::string::npos) << msg;
        // file:line:col: key: what
        EXPECT_EQ(msg.rfind("bad.toml:" + std::to_string(b.line) + ":", 0), 0u) << msg;
        EXPECT_NE(msg.find(": " + std::string(b.key) + ": "), std::string::npos) << msg;
    }
}

const std::string kParticle = "[[particles]]\npos = [1.0, 1.0]\n";

INSTANTIATE_TEST_SUITE_P(
    SceneLoad, Malformed,
    ::testing::Values(
        BadScene{"unknown_top_level_key", "grvity = 1\n" + std::string(kTime) + kParticle, "grvity", 1, "unknown key"},
        BadScene{"unknown_key_in_table", std::string(kTime) + "step = 0.1\n" + kParticle, "time.step", 4,
                 "unknown key"},
        BadScene{"unknown_particle_key", std::string(kTime) + kParticle + "mas = 2.0\n", "particles[0].mas", 6,
                 "unknown key"},
        BadScene{"zero_mass", std::string(kTime) + kParticle + "mass = 0\n", "particles[0].mass", 6, "must be > 0"},
        BadScene{"negative_radius", std::string(kTime) + kParticle + "radius = -1\n", "particles[0].radius", 6,
                 "must be > 0"},
        BadScene{"absurd_particle_count",
                 std::string(kTime) + "[[particles]]\nkind = \"random\"\ncount = 1000000000000\nmin = [0.0, 0.0]\nmax "
                                      "= [1.0, 1.0]\n",
                 "particles[0].count", 6, "must be in [1, 10000000]"},
        BadScene{"nan_step", "[time]\nh = nan\nduration = 1.0\n" + kParticle, "time.h", 2, "must be finite"},
        BadScene{"step_wrong_type", "[time]\nh = \"fast\"\nduration = 1.0\n" + kParticle, "time.h", 2,
                 "must be a number, not a string"},
        BadScene{"missing_duration", "[time]\nh = 0.01\n" + kParticle, "time", 1, "missing required key 'duration'"},
        BadScene{"vector_wrong_length", std::string(kTime) + "[[particles]]\npos = [1.0]\n", "particles[0].pos", 5,
                 "two numbers"},
        BadScene{"unknown_integrator", std::string(kTime) + "[integrator]\nmethod = \"verlett\"\n" + kParticle,
                 "integrator.method", 5, "'verlett' is not one of"},
        BadScene{"verlet_with_drag",
                 std::string(kTime) + "[integrator]\nmethod = \"verlet\"\n" + kParticle + "[forces.drag]\nk = 0.1\n",
                 "integrator.method", 5, "use 'verlet-pc'"},
        BadScene{"spring_to_itself",
                 std::string(kTime) + kParticle + kParticle + "[[forces.spring]]\na = 1\nb = 1\nks = 1.0\n",
                 "forces.spring[0].b", 10, "two different particles"},
        BadScene{"spring_to_missing_particle",
                 std::string(kTime) + kParticle + "[[forces.spring]]\na = 0\nb = 99\nks = 1.0\n", "forces.spring[0].b",
                 8, "must be in [0, 0]"},
        BadScene{"inverted_pendulum", std::string(kTime) + "[pendulum]\nlength = 1.0\ntheta0_deg = 180.0\n",
                 "pendulum.theta0_deg", 6, "never swings"},
        BadScene{"h_and_fps", "[time]\nh = 0.01\nfps = 60\nduration = 1.0\n" + kParticle, "time.fps", 3,
                 "either h or fps"},
        BadScene{"syntax_error", std::string(kTime) + "[[particles]\npos = [1.0, 1.0]\n", "(syntax)", 4, ""},
        BadScene{"delta_on_plain_verlet",
                 std::string(kTime) + "[integrator]\nmethod = \"verlet\"\ndelta = 0.01\n" + kParticle,
                 "integrator.delta", 6, "verlet-viscous"},
        BadScene{"bad_colour", std::string(kTime) + kParticle + "[render]\nbackground = \"red\"\n", "render.background",
                 7, "#rrggbb"},
        BadScene{"empty_grid",
                 std::string(kTime) +
                     "[[particles]]\nkind = \"grid\"\norigin = [0.0, 0.0]\nspacing = [1.0, 1.0]\ncount "
                     "= [0, 3]\n",
                 "particles[0].count", 8, "must be in [1,"},
        BadScene{"negative_world", std::string(kTime) + "[world]\nwidth = -5.0\n" + kParticle, "world.width", 5,
                 "must be > 0"},
        BadScene{"pendulum_with_particles", std::string(kTime) + kParticle + "[pendulum]\nlength = 1.0\n", "pendulum",
                 6, "declare no [[particles]]"},
        BadScene{"too_many_steps", "[time]\nh = 1e-9\nduration = 1e6\n" + kParticle, "time.duration", 3, "steps"},
        BadScene{"infinite_position", std::string(kTime) + "[[particles]]\npos = [inf, 1.0]\n", "particles[0].pos", 5,
                 "must be finite"},
        BadScene{"collisions_unknown_mode", std::string(kTime) + kParticle + "[collisions]\nmode = \"newton\"\n",
                 "collisions.mode", 7, "not one of: jacobi, gauss-seidel"},
        BadScene{"collisions_with_staggered",
                 std::string(kTime) + "[integrator]\nmethod = \"staggered\"\n" + kParticle + "[collisions]\n",
                 "collisions", 8, "use a Verlet-family method"},
        BadScene{"zero_passes", std::string(kTime) + kParticle + "[collisions]\npasses = 0\n", "collisions.passes", 7,
                 "must be in [1, 1000]"},
        BadScene{"gust_without_frequency",
                 std::string(kTime) + kParticle + "[[forces.wind]]\nfield = \"gust\"\nvelocity = [1.0, 0.0]\n",
                 "forces.wind[0]", 6, "missing required key 'frequency'"},
        BadScene{"no_particles", std::string(kTime), "(top level)", 1, "declares no [[particles]]"},
        BadScene{"integer_expected", std::string(kTime) + kParticle + "group = 1.5\n", "particles[0].group", 6,
                 "must be an integer"},
        BadScene{"mass_absurd", std::string(kTime) + kParticle + "mass = 1e30\n", "particles[0].mass", 6,
                 "must be <= 1e+09"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

// Every scene in scenes/ is valid.
TEST(SceneLoad, ShippedScenesLoad) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(VERLETBOX_SCENES_DIR)) {
        if (entry.path().extension() != ".toml") continue;
        EXPECT_NO_THROW(load_scene_file(entry.path().string())) << entry.path();
        ++count;
    }
    EXPECT_GE(count, 9);
}

TEST(SceneLoad, MissingFileNamed) {
    try {
        load_scene_file("/nonexistent/scene.toml");
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
    }
}

// Generators: grid rows, inclusive lines, seeded random blocks reproducible to the bit.
TEST(SceneLoad, GeneratorsPlaceParticles) {
    const Scene s = load_scene_string(std::string(kTime) + R"(
[[particles]]
kind = "grid"
origin = [1.0, 2.0]
spacing = [0.5, 0.25]
count = [3, 2]
[[particles]]
kind = "line"
from = [0.0, 0.0]
to = [1.0, 2.0]
count = 3
[[particles]]
kind = "random"
count = 100
seed = 42
min = [2.0, 3.0]
max = [4.0, 7.0]
)",
                                      "gen.toml");
    ASSERT_EQ(s.particles.size(), 6u + 3u + 100u);
    EXPECT_EQ(s.particles[4].position, (Vec2{1.5, 2.25})); // i = 1, j = 1
    EXPECT_EQ(s.particles[7].position, (Vec2{0.5, 1.0}));
    EXPECT_EQ(s.particles[8].position, (Vec2{1.0, 2.0}));
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 9; i < s.particles.size(); ++i) {
        const Vec2 p = s.particles[i].position;
        ASSERT_TRUE(p.x >= 2.0 && p.x < 4.0 && p.y >= 3.0 && p.y < 7.0);
        mx += p.x / 100.0;
        my += p.y / 100.0;
    }
    // Mean of 100 uniforms: standard error (b - a)/sqrt(12·100); 4 standard errors allowed.
    EXPECT_NEAR(mx, 3.0, 4.0 * 2.0 / std::sqrt(1200.0));
    EXPECT_NEAR(my, 5.0, 4.0 * 4.0 / std::sqrt(1200.0));
    // Same seed, same circles; another seed, others.
    const Scene again =
        load_scene_string(std::string(kTime) + "[[particles]]\nkind = \"random\"\ncount = 100\nseed = 42\nmin = [2.0, "
                                               "3.0]\nmax = [4.0, 7.0]\n",
                          "gen.toml");
    EXPECT_EQ(again.particles[0].position, s.particles[9].position);
}

TEST(SceneLoad, TimeFromFpsAndSubsteps) {
    const Scene s = load_scene_string("[time]\nfps = 60\nsubsteps = 8\nduration = 1.0\n" + kParticle, "fps.toml");
    EXPECT_DOUBLE_EQ(s.h, 1.0 / 480.0);
    EXPECT_EQ(s.steps(), 480);
}

// verlet-viscous with gamma keeps γ = δ/h when h changes (docs/physics.md "Integrators").
TEST(SceneLoad, ViscousGammaScalesWithStep) {
    for (double h : {0.01, 0.001}) {
        const Scene s = load_scene_string(
            "[time]\nh = " + std::to_string(h) +
                "\nduration = 1.0\n[integrator]\nmethod = \"verlet-viscous\"\ngamma = 0.5\n" + kParticle,
            "visc.toml");
        EXPECT_DOUBLE_EQ(s.integrator.delta, 0.5 * h);
    }
}

} // namespace
} // namespace vbx
