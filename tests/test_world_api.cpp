// The public C++ API (include/verletbox/): a world built in code without a scene file, the
// checks a definition must pass, and getters that read without changing the motion.
#include <gtest/gtest.h>

#include <stdexcept>

#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "test_support.h"

namespace vbx {
namespace {

WorldDef projectile() {
    WorldDef d;
    d.h = 1.0 / 64; // a power of two: every product below is exact in double
    d.integrator.method = Method::velocity_verlet;
    d.forces.gravity = Vec2{0.0, -8.0};
    d.particles.push_back({.position = {1.0, 2.0}, .velocity = {3.0, 4.0}});
    return d;
}

// Velocity Verlet is exact on constant acceleration: x = x0 + v0 t + g t²/2, v = v0 + g t.
// With h = 2⁻⁶, t = 1 and these numbers every intermediate is a short binary fraction, so the
// match is to the last bit, not to a tolerance.
TEST(WorldApi, BuiltInCodeFollowsTheClosedForm) {
    World w(projectile());
    w.step(64);
    EXPECT_EQ(w.steps_taken(), 64);
    EXPECT_DOUBLE_EQ(w.time(), 1.0);
    EXPECT_EQ(w.positions()[0], 1.0 + 3.0);
    EXPECT_EQ(w.positions()[1], 2.0 + 4.0 - 4.0);
    EXPECT_EQ(w.velocities()[1], 4.0 - 8.0);
    EXPECT_EQ(w.kinetic_energy(), 0.5 * (9.0 + 16.0));
}

TEST(WorldApi, RefusesADefinitionItCannotRun) {
    struct Case {
        const char* name;
        void (*spoil)(WorldDef&);
        const char* says;
    };
    const Case cases[] = {
        {"zero step", [](WorldDef& d) { d.h = 0.0; }, "h must be"},
        {"negative mass", [](WorldDef& d) { d.particles[0].mass = -1.0; }, "particles[0].mass"},
        {"NaN position", [](WorldDef& d) { d.particles[0].position.x = std::nan(""); }, "particles[0]: position"},
        {"restitution above 1", [](WorldDef& d) { d.particles[0].restitution = 1.5; }, "restitution"},
        {"spring past the end",
         [](WorldDef& d) {
             d.forces.springs.push_back({0, 7, 1.0, 1.0, 0.0});
         },
         "springs[0]"},
        {"anchor past the end",
         [](WorldDef& d) {
             d.forces.anchors.push_back({3, {}, 1.0, 1.0, 0.0});
         },
         "anchors[0]"},
        {"drag on plain Verlet",
         [](WorldDef& d) {
             d.integrator.method = Method::verlet;
             d.forces.drag = Drag{0.1, 2.0};
         },
         "reads the velocity"},
    };
    for (const Case& c : cases) {
        WorldDef d = projectile();
        c.spoil(d);
        EXPECT_NE(check_world_def(d).find(c.says), std::string::npos) << c.name << ": " << check_world_def(d);
        EXPECT_THROW(World{d}, std::invalid_argument) << c.name;
    }
    EXPECT_EQ(check_world_def(projectile()), "");
}

// Reading velocities (reconstructed for the Verlet family with a force evaluation), energies,
// overlaps and the hash between steps must not change the motion: the same final hash as a
// run that reads nothing.
TEST(WorldApi, ReadingDoesNotChangeTheMotion) {
    for (const char* name : {"chain.toml", "galton.toml", "cradle.toml"}) {
        const Scene s = load_scene_file(test::scene_path(name));
        World quiet(s), watched(s);
        for (int i = 0; i < 200; ++i) {
            quiet.step();
            watched.step();
            (void)watched.velocities();
            (void)watched.kinetic_energy();
            (void)watched.overlap_stats();
            (void)watched.state_hash();
        }
        EXPECT_EQ(quiet.state_hash(), watched.state_hash()) << name;
        EXPECT_EQ(quiet.force_evaluations(), watched.force_evaluations()) << name;
    }
}

TEST(WorldApi, MovesKeepTheState) {
    World a(projectile());
    a.step(10);
    const std::string hash = a.state_hash();
    World b(std::move(a));
    EXPECT_EQ(b.state_hash(), hash);
    World c(projectile());
    c = std::move(b);
    EXPECT_EQ(c.steps_taken(), 10);
    EXPECT_EQ(c.state_hash(), hash);
}

// Each enum's one name table reads back what it prints, with no name twice; the integrator
// table has one row per method, in enum order.
template <class E>
void expect_round_trip(const char* what) {
    const std::vector<std::string_view> names = names_of<E>();
    EXPECT_GE(names.size(), 2u) << what;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::optional<E> v = from_name<E>(names[i]);
        ASSERT_TRUE(v) << what << ": " << names[i];
        EXPECT_EQ(name_of(*v), names[i]) << what;
        for (std::size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]) << what;
    }
    EXPECT_FALSE(from_name<E>("no-such-name")) << what;
}

TEST(WorldApi, NameTablesRoundTrip) {
    expect_round_trip<RelaxMode>("RelaxMode");
    expect_round_trip<MassSplit>("MassSplit");
    expect_round_trip<BroadPhase>("BroadPhase");
    expect_round_trip<ContactResponse>("ContactResponse");
    expect_round_trip<WindField>("WindField");
    expect_round_trip<VerletStart>("VerletStart");
    expect_round_trip<ColorMode>("ColorMode");
    const auto table = methods();
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(table[i].method), i) << table[i].name;
        EXPECT_EQ(method_from_name(table[i].name), table[i].method);
        EXPECT_EQ(&method_info(table[i].method), &table[i]);
    }
}

} // namespace
} // namespace vbx
