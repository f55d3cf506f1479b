// Determinism (docs/architecture.md "Determinism"): every scene below, run with 1, 2, 3 and 8 threads, and
// on the baseline kernels as well as the best this CPU runs (verletbox/kernels.h), ends in the
// same state to the last bit, and that state is pinned. A change in any bit of any position
// or velocity changes the hash; a commit that changes one on purpose says why and pastes the
// printed value.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

#include <verletbox/kernels.h>
#include <verletbox/scene_load.h>

#include "simulation.h"
#include "test_support.h"

namespace vbx {
namespace {

struct Case {
    std::string name;
    std::string file;
    double duration; // s; 0: the scene's own
    std::function<void(Scene&)> change = nullptr;
    std::string pinned;
};

// The pile with restitution and friction everywhere runs the velocity pass's material path on
// row blocks split across threads (5,000 circles: several blocks a thread).
void rough(Scene& s) {
    for (ParticleDef& p : s.particles) p.restitution = 0.5, p.friction = 0.3;
    s.collisions->wall_restitution = 0.5;
    s.collisions->wall_friction = 0.3;
    s.collisions->restitution_threshold = 0.5;
}

// The impulse pass warm-started, with and without material (its friction path).
void warm(Scene& s) { s.collisions->warm_start = true; }
void rough_warm(Scene& s) { rough(s), warm(s); }

const Case kCases[] = {
    {"chain", "chain.toml", 0.0, nullptr, "63f358f45151cbcf"},
    {"galton_3s", "galton.toml", 3.0, nullptr, "4d1aca4135083c9c"},
    {"projectile", "projectile.toml", 0.0, nullptr, "3a67fa19bc07de13"},
    {"spring", "spring.toml", 0.0, nullptr, "583ff3b7f5661757"},
    {"damped_spring", "damped_spring.toml", 0.0, nullptr, "34dee78f70fd5d16"},
    {"wind", "wind.toml", 0.0, nullptr, "f679c26ef3d5c7e7"},
    {"pendulum_90", "pendulum_90.toml", 0.0, nullptr, "ddbf0d4c06a1059d"},
    {"hard_same_point", "hard_same_point.toml", 2.0, nullptr, "73f76a8a06df0224"},
    {"hourglass", "hourglass.toml", 2.0, nullptr, "0a572c1744791649"},
    {"pile_5k_rough", "pile_5k.toml", 1.5, rough, "88c89126c71fc71c"},
    {"pile_5k_warm", "pile_5k.toml", 1.5, warm, "a803675f9dc287e9"},
    {"pile_5k_rough_warm", "pile_5k.toml", 1.5, rough_warm, "c4c85a9a21f9cc7b"},
    // Warm-started on a hard case (500 circles from one point) and among static circles.
    {"hard_same_point_warm", "hard_same_point.toml", 1.0, warm, "70ba373edbd42c83"},
    {"hourglass_warm", "hourglass.toml", 2.0, warm, "43f68425001ca591"},
};

// Printed by its name (gtest would print the bytes of the struct).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Determinism : public ::testing::TestWithParam<Case> {};

// The kernels in use for the life of a scope, then the best again.
struct KernelsInUse {
    explicit KernelsInUse(Kernels k) { use_kernels(k); }
    ~KernelsInUse() { use_kernels(best_kernels()); }
};

TEST_P(Determinism, SameStateForAnyThreadCountAndKernelsAndPinned) {
    const Case& c = GetParam();
    Scene s = load_scene_file(test::scene_path(c.file));
    if (c.duration > 0.0) s.duration = c.duration;
    if (c.change) c.change(s);
    RunOptions o;
    o.threads = 1;
    const std::string one = run_scene(s, o).state_hash;
    for (unsigned t : {2u, 3u, 8u}) {
        o.threads = t;
        EXPECT_EQ(run_scene(s, o).state_hash, one) << c.name << ", " << t << " threads";
    }
    // The same loops compiled for another instruction set: no FMA is formed and no sum is
    // reordered, so every operation rounds as in baseline x86-64.
    if (best_kernels() != Kernels::baseline) {
        const KernelsInUse baseline(Kernels::baseline);
        o.threads = 2;
        EXPECT_EQ(run_scene(s, o).state_hash, one) << c.name << ", baseline kernels";
    } else {
        std::printf("%s: this CPU runs only the baseline kernels; the other set is not compared\n", c.name.c_str());
    }
    EXPECT_EQ(one, c.pinned) << c.name << " state_hash is now " << one;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Determinism, ::testing::ValuesIn(kCases),
                         [](const auto& test_info) { return test_info.param.name; });

} // namespace
} // namespace vbx
