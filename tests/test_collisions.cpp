// Collisions in the World, on the shipped scenes: what relaxation with total damping must do
// (rest, stop, stay inside), the hard cases of docs/scenes.md "Shipped scenes" (hard cases), and determinism across
// threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>
#include <verletbox/world.h>

#include "advisories.h"
#include "simulation.h"
#include "solver.h"
#include "test_support.h"

namespace vbx {
namespace {

Scene shipped(const char* name) { return load_scene_file(test::scene_path(name)); }

void run_to_end(World& w, const Scene& s) {
    for (std::int64_t k = 0; k < s.steps(); ++k) w.step();
}

bool all_finite(World& w) {
    for (double q : w.positions())
        if (!std::isfinite(q)) return false;
    for (double q : w.velocities())
        if (!std::isfinite(q)) return false;
    return true;
}

// drop.toml: the circle lands and rests with its centre at y = r. The clamp is the last stage
// of a step, so at the end of every step after landing y is exactly r.
TEST(Collisions, DropRestsAtRadius) {
    const Scene s = shipped("drop.toml");
    World w(s);
    run_to_end(w, s);
    EXPECT_EQ(w.positions()[1], 0.5);
    EXPECT_EQ(w.velocities()[1], 0.0); // total damping: x_i = x_{i-1}
    EXPECT_EQ(w.positions()[0], 2.0);
}

// head_on.toml: equal circles meeting at 2 m/s each stop (total damping), touching.
TEST(Collisions, HeadOnEqualCirclesStop) {
    const Scene s = shipped("head_on.toml");
    World w(s);
    run_to_end(w, s);
    const auto x = w.positions();
    EXPECT_NEAR(x[2] - x[0], 1.0, 1e-12);         // centres r₁ + r₂ apart
    EXPECT_NEAR(0.5 * (x[0] + x[2]), 5.0, 1e-12); // symmetric: met in the middle
    EXPECT_LT(w.kinetic_energy(), 1e-20);
    EXPECT_EQ(x[1], 2.0);
}

// wall.toml: thrown against the right wall, it stops there and ends in the bottom-right corner.
TEST(Collisions, WallStopsCircleInsideWindow) {
    const Scene s = shipped("wall.toml");
    World w(s);
    for (std::int64_t k = 0; k < s.steps(); ++k) {
        w.step();
        const double x = w.positions()[0], y = w.positions()[1];
        ASSERT_TRUE(x >= 0.25 && x <= 5.75 && y >= 0.25 && y <= 3.75) << "step " << k; // never outside
    }
    EXPECT_EQ(w.positions()[0], 5.75);
    EXPECT_EQ(w.positions()[1], 0.25);
}

// A settled pile: the circles stop and the overlaps left are small. 400 circles (r = 0.5 m)
// dropped from a lattice, Gauss–Seidel at 8 substeps × 1 pass. Measured: 0.23 J per circle
// at 3 s, 0.014 at 6 s (still sliding), 1e-5 at 20 s.
TEST(Collisions, SmallPileSettles) {
    const Scene s = shipped("pile_400.toml");
    World w(s, 2);
    run_to_end(w, s);
    const OverlapStats o = w.overlap_stats();
    // Overlap under the weight of ~20 layers at 8 substeps: mean below 1% of r, max below 10%.
    EXPECT_LT(o.mean_overlap_fraction, 0.01);
    EXPECT_LT(o.max_overlap_fraction, 0.10);
    EXPECT_GT(o.contacts, 600u); // a packed pile, not a heap of loose circles
    // Residual kinetic energy per circle below a millijoule (rms speed < 4.5 cm/s): at rest.
    EXPECT_LT(w.kinetic_energy() / 400.0, 1e-3);
    // All inside the window.
    const auto x = w.positions();
    for (std::size_t i = 0; i < w.size(); ++i) ASSERT_TRUE(x[2 * i] >= 0.5 && x[2 * i] <= 19.5 && x[2 * i + 1] >= 0.5);
}

// hard_same_point.toml: 500 circles on one point separate, stay finite, and spread out.
TEST(HardCases, SpawnedOnOnePointSeparate) {
    const Scene s = shipped("hard_same_point.toml");
    World w(s, 2);
    w.step();
    ASSERT_TRUE(all_finite(w));
    run_to_end(w, s);
    ASSERT_TRUE(all_finite(w));
    const OverlapStats o = w.overlap_stats();
    EXPECT_LT(o.max_overlap_fraction, 0.2); // separated: no pair is left deeply overlapping
    EXPECT_LT(o.mean_overlap_fraction, 0.02);
}

// A hexagonal pile 70 circles wide and 70 rows high (4,865 circles, r = 0.5 m), exactly
// touching and wall to wall: the separation before the first step finds only rounding to
// push, and stops once no pass moves a circle by more than 64 ulps of the window's side.
// Before that rule two circles passed one ulp (2.2e-16 m) back and forth for all 20,000
// passes, 7 s of start-up. Bounds: under 100 passes (measured 1), and no circle
// moved by more than 1e-12 m (rounding near 60 m is 7e-15 m a step).
TEST(HardCases, TouchingPileStartsWithoutEndlessSeparation) {
    const int wide = 70, rows = 70;
    const double dy = std::sqrt(3.0) / 2.0;
    std::string toml = "name = 'hex'\n[world]\nwidth = " + std::to_string(wide) +
                       ".0\nheight = " + std::to_string(rows * dy + 2.0) +
                       "\n[time]\nfps = 60\nsubsteps = 8\nduration = 1.0\n";
    char line[256];
    for (int r = 0; r < rows; ++r) {
        const double y = 0.5 + r * dy, x0 = r % 2 ? 1.0 : 0.5;
        std::snprintf(
            line, sizeof line,
            "[[particles]]\nkind = 'line'\ncount = %d\nfrom = [%.17g, %.17g]\nto = [%.17g, %.17g]\nradius = 0.5\n",
            wide - r % 2, x0, y, wide - x0, y);
        toml += line;
    }
    toml += "[forces.gravity]\ng = [0.0, -10.0]\n[collisions]\n";
    const Scene s = load_scene_string(toml, "hex_70x70");
    const Solver solver(s, 1);
    EXPECT_LT(solver.initial_separation().passes, 100) << "passes: " << solver.initial_separation().passes;
    Scene placed = s;
    placed.collisions.reset(); // the centres as placed: nothing separates them
    World start(placed);
    ASSERT_EQ(solver.size(), 4865u);
    double moved = 0.0;
    for (std::size_t i = 0; i < 2 * solver.size(); ++i)
        moved = std::max(moved, std::abs(solver.positions()[i] - start.positions()[i]));
    EXPECT_LE(moved, 1e-12);
}

// Which circles cannot fit in their window, against the two bounds it rests on: equal circles
// cover at most π/(2√3) of any region (Thue), and circles of any radii at most all of it. The
// test is on moving circles only (static ones may overlap each other by design).
TEST(HardCases, CirclesThatCannotFitAreTheOnesPastTheDensestPacking) {
    const double thue = std::numbers::pi / (2.0 * std::sqrt(3.0));
    // 100 equal circles of r = 0.5 m: 78.54 m² of circle. A window of area A holds them only if
    // 78.54 <= thue A, i.e. A >= 86.60 m².
    const std::vector<double> equal(100, 0.5);
    const std::vector<std::uint8_t> moving(100, 0), half_static = [] {
        std::vector<std::uint8_t> f(100, 0);
        for (std::size_t i = 0; i < 50; ++i) f[i] = 1;
        return f;
    }();
    const double area = 100 * std::numbers::pi * 0.25, side = std::sqrt(area / thue);
    EXPECT_TRUE(moving_circles_cannot_fit(equal, moving, side * 0.999, side));
    EXPECT_FALSE(moving_circles_cannot_fit(equal, moving, side * 1.001, side));
    EXPECT_FALSE(moving_circles_cannot_fit(equal, half_static, side * 0.6, side)); // 50 moving ones fit
    // Two radii: denser packings than Thue's exist, so only more circle than window is sure.
    std::vector<double> mixed = equal;
    mixed[0] = 0.25;
    const double mixed_area = 99 * std::numbers::pi * 0.25 + std::numbers::pi * 0.0625;
    EXPECT_FALSE(moving_circles_cannot_fit(mixed, moving, side * 0.999, side));
    EXPECT_TRUE(moving_circles_cannot_fit(mixed, moving, 0.999 * mixed_area / side, side));
    EXPECT_FALSE(moving_circles_cannot_fit(mixed, moving, 1.001 * mixed_area / side, side));
}

// A jam that cannot be separated, 400 circles of r = 0.5 m placed in a 2 × 2 m box in a 12 × 12 m
// window (314 m² of circle in 144 m²), is given kMaxJammedSeparationPasses and no more, and
// is left spread over the window rather than where it was placed; a jam of the same circles
// that fits (a 20 × 20 lattice 10 % into each other with room around it) is given the passes it
// needs to settle, here more than the jammed cap (measured 1,858): the area, not the passes,
// tells them apart.
TEST(HardCases, JamThatCannotFitStopsSeparatingAtItsCap) {
    auto scene = [](const std::string& world, const std::string& particles) {
        return load_scene_string("name = 'jam'\n[world]\n" + world +
                                     "\n[time]\nfps = 60\nsubsteps = 8\nduration = 1.0\n[[particles]]\n" + particles +
                                     "\nradius = 0.5\n[collisions]\n",
                                 "jam");
    };
    const Scene jammed = scene("width = 12.0\nheight = 12.0",
                               "kind = 'random'\ncount = 400\nseed = 3\nmin = [5.0, 5.0]\nmax = [7.0, 7.0]");
    const Solver stuck(jammed, 1);
    EXPECT_EQ(stuck.initial_separation().passes, kMaxJammedSeparationPasses);
    EXPECT_EQ(stuck.initial_separation().cap, kMaxJammedSeparationPasses);
    EXPECT_TRUE(stuck.initial_separation().stopped_at_cap);
    double lo = 12.0, hi = 0.0;
    for (std::size_t i = 0; i < 2 * stuck.size(); ++i)
        lo = std::min(lo, stuck.positions()[i]), hi = std::max(hi, stuck.positions()[i]);
    EXPECT_LT(lo, 1.0); // from a 2 m box to the walls: within a radius and a half of them
    EXPECT_GT(hi, 11.0);

    const Scene fits = scene("width = 60.0\nheight = 60.0",
                             "kind = 'grid'\norigin = [20.0, 20.0]\nspacing = [0.9, 0.9]\ncount = [20, 20]");
    const Solver spread(fits, 1);
    EXPECT_GT(spread.initial_separation().passes, kMaxJammedSeparationPasses)
        << "passes: " << spread.initial_separation().passes;
    EXPECT_LT(spread.initial_separation().passes, kMaxInitialSeparationPasses); // it settles
    EXPECT_EQ(spread.initial_separation().cap, kMaxInitialSeparationPasses);
    EXPECT_FALSE(spread.initial_separation().stopped_at_cap);

    // `check` and `run` say which of the two a scene is.
    auto says_capped = [](const Scene& s) {
        bool capped = false;
        for (const Advisory& a : advisories(s))
            capped |= a.text.find("overlaps at t = 0") != std::string::npos &&
                      a.text.find("for at most 1024 passes, as they cannot all fit") != std::string::npos;
        return capped;
    };
    EXPECT_TRUE(says_capped(jammed));
    EXPECT_FALSE(says_capped(fits));
}

// An n × n lattice of r = 0.5 m placed 10 % into itself (spacing 0.9 m) from (origin, origin)
// in a square window of side `window`, for 0.25 s at 8 substeps; `mode` the relaxation's.
Scene lattice_jam(int n, double window, double origin, const char* mode = "gauss-seidel") {
    std::ostringstream toml;
    toml << "name = 'jam'\n[world]\nwidth = " << window << "\nheight = " << window
         << "\n[time]\nfps = 60\nsubsteps = 8\nduration = 0.25\n[[particles]]\nkind = 'grid'\norigin = [" << origin
         << ", " << origin << "]\nspacing = [0.9, 0.9]\ncount = [" << n << ", " << n
         << "]\nradius = 0.5\n[collisions]\nmode = '" << mode << "'\n";
    return load_scene_string(toml.str(), "jam");
}

// Jams that fit but spread slowly, with room around them. A 64 × 64 lattice was still spreading
// after the 20,000 plain Gauss–Seidel passes (measured: every pass moved some circle); a 50 × 50
// lattice took 10,460 plain Jacobi passes. With the over-relaxed tail after
// kSeparationPlainPasses both settle (the Jacobi one in 4,195, so within 1,000 of the plain
// passes' count, which the plain ones fail), with under 1e-9 m of their 0.1 m overlaps left
// (measured 5e-11; plain passes that settle a 40 × 40 lattice leave 5e-10), and start at rest
// and stay there: no push is left over for the steps to turn into speed.
TEST(HardCases, SlowJamsSettleWithTheOverRelaxedTail) {
    auto settles = [](const Scene& s, int most_passes) {
        World world(s, 2);
        const InitialSeparation sep = world.initial_separation();
        EXPECT_FALSE(sep.stopped_at_cap) << "passes: " << sep.passes;
        EXPECT_GT(sep.passes, kSeparationPlainPasses); // the tail ran
        EXPECT_LT(sep.passes, most_passes);
        EXPECT_LT(world.overlap_stats().max_overlap, 1e-9);
        EXPECT_EQ(world.kinetic_energy(), 0.0);
        world.step(s.steps());
        EXPECT_LT(world.kinetic_energy(), 1e-12) << "thousands of circles of 1 kg: under 0.02 µm/s each";
        EXPECT_LT(world.overlap_stats().max_overlap, 1e-9);
    };
    settles(lattice_jam(64, 120.0, 30.0), kMaxInitialSeparationPasses);
    settles(lattice_jam(50, 100.0, 30.0, "jacobi"), kSeparationPlainPasses + 1000);
}

// The separation tells a progress callback after every pass (what `run` shows as its
// "separating overlapping circles" line): passes 1, 2, … up to the count initial_separation()
// gives, each with its cap, and the callback changes nothing (the same state, bit for bit).
TEST(HardCases, SeparationTellsItsProgressAfterEveryPass) {
    const Scene s = lattice_jam(20, 40.0, 10.0);
    std::vector<std::pair<int, int>> told;
    const World world(s, 2, [&](int passes, int cap) { told.emplace_back(passes, cap); });
    const InitialSeparation sep = world.initial_separation();
    ASSERT_GT(sep.passes, 10); // a jam that takes passes
    ASSERT_EQ(told.size(), static_cast<std::size_t>(sep.passes));
    for (std::size_t k = 0; k < told.size(); ++k) {
        EXPECT_EQ(told[k].first, static_cast<int>(k) + 1);
        EXPECT_EQ(told[k].second, sep.cap);
    }
    EXPECT_EQ(world.state_hash(), World(s, 2).state_hash());
}

// The solver renumbers its arrays into grid order every few sorts (Solver::renumber). That must
// change no bit of anything a user sees: a solver that renumbers at every sort is compared with
// one that never does, at every frame, on pile_400 made to use every per-circle input (springs
// and anchors between ids, static circles, restitution and friction, masses that differ, the
// warm-started impulse pass) and on galton (static pegs) and hard_same_point (coincident
// centres, whose push direction is drawn from the two ids), with the methods that keep a
// velocity as state as well as Verlet, on 2 threads. The positions stay one array that
// follows the world (the Python module hands out views of it), from the first time they are
// handed out: a third solver hands them out only at frame 60 (until then its hash and energy
// read them worked out when asked), and its array follows it from there.
TEST(Renumbering, ChangesNothingAUserSees) {
    auto every_input = [](Scene s) {
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            ParticleDef& p = s.particles[i];
            p.mass = 1.0 + static_cast<double>(i % 5);
            if (i % 3 == 0) p.restitution = 0.5, p.friction = 0.3;
            if (i >= 300 && i < 306) p.fixed = true;
        }
        for (std::uint32_t k = 0; k < 40; ++k) {
            const Vec2 a = s.particles[2 * k].position, b = s.particles[2 * k + 1].position;
            s.forces.springs.push_back({2 * k, 2 * k + 1, 50.0, std::hypot(a.x - b.x, a.y - b.y), 0.5});
        }
        for (std::uint32_t i = 100; i < 110; ++i)
            s.forces.anchors.push_back({i, s.particles[i].position + Vec2{0.0, 0.5}, 20.0, 0.0, 0.2});
        return s;
    };
    struct Variant {
        std::string name;
        Scene scene;
    };
    std::vector<Variant> variants;
    const Scene pile = every_input(shipped("pile_400.toml"));
    for (Method m : {Method::verlet, Method::leapfrog, Method::velocity_verlet}) {
        Scene s = pile;
        s.integrator.method = m;
        variants.push_back({std::string("pile_400, ") + std::string(method_name(m)), s});
    }
    Scene warm = shipped("pile_400.toml");
    warm.collisions->warm_start = true;
    variants.push_back({"pile_400, warm start", warm});
    variants.push_back({"galton", shipped("galton.toml")});
    variants.push_back({"hard_same_point", shipped("hard_same_point.toml")});
    for (Variant& v : variants) {
        const Scene& s = v.scene;
        Solver never(s, 2, 0), always(s, 2, 1), late(s, 2, 1);
        const std::span<const double> held = always.positions(); // one array for the world's life
        std::span<const double> late_held;                       // `late` hands its positions out at frame 60
        const std::int64_t frames = std::min<std::int64_t>(s.steps() / s.substeps, 120);
        for (std::int64_t f = 0; f < frames; ++f) {
            for (int k = 0; k < s.substeps; ++k) never.step(), always.step(), late.step();
            ASSERT_EQ(never.state_hash(), late.state_hash()) << v.name << ", frame " << f; // worked out when asked
            ASSERT_EQ(never.potential_energy(), late.potential_energy()) << v.name << ", frame " << f;
            if (f == 60) late_held = late.positions();
            if (f >= 60) {
                ASSERT_EQ(late.positions().data(), late_held.data()) << v.name << ", frame " << f;
                ASSERT_TRUE(std::ranges::equal(never.positions(), late_held)) << v.name << ", frame " << f;
            }
            ASSERT_TRUE(std::ranges::equal(never.positions(), always.positions())) << v.name << ", frame " << f;
            ASSERT_TRUE(std::ranges::equal(never.velocities(), always.velocities())) << v.name << ", frame " << f;
            ASSERT_EQ(never.kinetic_energy(), always.kinetic_energy()) << v.name << ", frame " << f;
            ASSERT_EQ(never.potential_energy(), always.potential_energy()) << v.name << ", frame " << f;
            const OverlapStats a = never.overlap_stats(), b = always.overlap_stats();
            ASSERT_EQ(a.contacts, b.contacts) << v.name;
            ASSERT_EQ(a.max_overlap, b.max_overlap) << v.name;
            ASSERT_EQ(a.mean_overlap, b.mean_overlap) << v.name;
            ASSERT_EQ(never.state_hash(), always.state_hash()) << v.name << ", frame " << f;
            ASSERT_EQ(always.positions().data(), held.data()) << v.name << ", frame " << f;
        }
        EXPECT_EQ(never.renumbers(), 0u) << v.name;
        EXPECT_GT(always.renumbers(), 10u) << v.name; // it did renumber, many times
        // The public acceleration of a state given by id, against the one that never renumbered.
        std::vector<double> a1(2 * s.particles.size()), a2(a1.size());
        never.acceleration_by_id(never.time(), never.positions(), never.velocities(), a1);
        always.acceleration_by_id(always.time(), always.positions(), always.velocities(), a2);
        EXPECT_EQ(a1, a2) << v.name;
    }
}

// Each stage splits its work between the threads by how fast each ran its last part
// (ThreadPool::run_parts), so the split changes from run to run. It must change no bit: a
// solver on 1 thread against solvers whose every stage is split far from even, the shares
// changed at every frame (a thread with none, one with nearly all), at every frame for 90
// frames. pile_20k (20,000 circles, so every per-circle stage and the walls split in two as
// well as the rows and the contacts) on 2 threads; pile_400 with every per-circle input
// (only the rows and contacts split below 2 × kChunkGrain circles) and galton on 3.
TEST(Splitting, AnySplitOfTheStagesGivesTheSameBits) {
    Scene every = shipped("pile_400.toml");
    for (std::size_t i = 0; i < every.particles.size(); ++i) {
        ParticleDef& p = every.particles[i];
        p.mass = 1.0 + static_cast<double>(i % 5);
        if (i % 3 == 0) p.restitution = 0.5, p.friction = 0.3;
        if (i >= 300 && i < 306) p.fixed = true;
    }
    struct Variant {
        std::string name;
        Scene scene;
        std::vector<std::vector<double>> shares;
    };
    const std::vector<Variant> variants{
        {"pile_20k", shipped("pile_20k.toml"), {{0.1, 0.9}, {1.0, 0.0}, {0.7, 0.3}, {0.0, 1.0}}},
        {"pile_400, every input", every, {{0.0, 0.3, 0.7}, {0.6, 0.0, 0.4}, {0.1, 0.1, 0.8}, {0.5, 0.5, 0.0}}},
        {"galton", shipped("galton.toml"), {{0.2, 0.2, 0.6}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}}},
    };
    for (const Variant& v : variants) {
        const Scene& s = v.scene;
        Solver one(s, 1), split(s, static_cast<unsigned>(v.shares[0].size()));
        const std::int64_t frames = std::min<std::int64_t>(s.steps() / s.substeps, 90);
        for (std::int64_t f = 0; f < frames; ++f) {
            split.pool().fix_shares(v.shares[static_cast<std::size_t>(f) % v.shares.size()]);
            for (int k = 0; k < s.substeps; ++k) one.step(), split.step();
            ASSERT_TRUE(std::ranges::equal(one.positions(), split.positions())) << v.name << ", frame " << f;
            ASSERT_EQ(one.state_hash(), split.state_hash()) << v.name << ", frame " << f;
        }
        EXPECT_GT(one.overlap_stats().contacts, 100u) << v.name; // the contact stages had work
    }
}

// By default a solver renumbers from kRenumberCircles circles on, and not below.
TEST(Renumbering, OnByDefaultFromTheThreshold) {
    Solver small(shipped("pile_400.toml"), 1);
    for (int k = 0; k < 200; ++k) small.step();
    EXPECT_EQ(small.renumbers(), 0u);
    const Scene big = shipped("pile_100k.toml");
    ASSERT_GE(big.particles.size(), kRenumberCircles);
    Solver solver(big, 2);
    // Its circles change cell once they have fallen about a cell (half a second), and then at
    // nearly every step.
    for (int k = 0; k < 600 && solver.renumbers() == 0; ++k) solver.step();
    EXPECT_GE(solver.renumbers(), 1u);
}

// hard_coincident.toml: two coincident circles end exactly touching after the first step.
TEST(HardCases, CoincidentCentres) {
    const Scene s = shipped("hard_coincident.toml");
    World w(s);
    w.step();
    const auto x = w.positions();
    EXPECT_NEAR(std::hypot(x[2] - x[0], x[3] - x[1]), 0.5, 1e-15);
    EXPECT_TRUE(all_finite(w));
}

// Tunnelling: relaxation sees overlaps only at the end of a step, and pushes a circle out on
// the side its centre is on. Against a static peg of radius R head-on, a circle of radius r
// moving v h per step is therefore guaranteed to be stopped while v h < r + R (its centre
// cannot reach the peg's centre in one step), and can pass right through once
// v h > 2(r + R) (it can jump from one side to the other without ever overlapping).
double bullet_final_x(double speed, double start_x) {
    Scene s = shipped("hard_tunnel.toml");
    s.particles[0].velocity = {speed, 0.0};
    s.particles[0].position = {start_x, 1.5};
    World w(s);
    run_to_end(w, s);
    return w.positions()[0];
}

TEST(HardCases, TunnellingGuarantee) {
    const double h = 1.0 / 480.0, reach = 0.1; // r + R
    // v h = 0.0625 < r + R: stopped, whatever the phase of the approach.
    for (double phase = 0.0; phase < 1.0; phase += 0.125) {
        EXPECT_LT(bullet_final_x(30.0, 0.5 + phase * 30.0 * h), 3.0) << "phase " << phase;
    }
    // v h = 0.25 > 2(r + R) = 0.2: some phases pass through the wall.
    int through = 0;
    for (double phase = 0.0; phase < 1.0; phase += 0.125)
        through += bullet_final_x(120.0, 0.5 + phase * 120.0 * h) > 3.0;
    EXPECT_GT(through, 0);
    EXPECT_GT(120.0 * h, 2.0 * reach);
    // And `check` warns about that speed.
    Scene fast = shipped("hard_tunnel.toml");
    fast.particles[0].velocity = {120.0, 0.0};
    bool warned = false;
    for (const Advisory& a : advisories(fast)) warned |= a.warning && a.text.find("tunnel") != std::string::npos;
    EXPECT_TRUE(warned);
}

// hard_mass_ratio.toml: with the mass split the 1000 kg circle rests on the 1 kg one.
TEST(HardCases, MassRatioOneToThousand) {
    const Scene s = shipped("hard_mass_ratio.toml");
    World w(s);
    run_to_end(w, s);
    const auto x = w.positions();
    EXPECT_EQ(x[1], 0.5); // the light circle on the floor
    // The heavy one on top, touching: the floor refuses the light one's share of each push and
    // hands it to the heavy one, so the pair is resolved in one pass (rounding only).
    EXPECT_NEAR(x[3], 1.5, 1e-12);
    EXPECT_LT(w.kinetic_energy(), 1e-20);
    EXPECT_NEAR(x[2], 2.0, 1e-9); // straight above: nothing pushed it sideways
    EXPECT_TRUE(all_finite(w));
}

// hard_outside.toml: circles outside are brought in by the first step; the one wider than the
// window's height is held at its middle.
TEST(HardCases, CirclesOutsideAreBroughtIn) {
    const Scene s = shipped("hard_outside.toml");
    World w(s);
    w.step();
    const auto x = w.positions();
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_GE(x[2 * i], 0.4 - 1e-12) << i;
        EXPECT_LE(x[2 * i], 7.6 + 1e-12) << i;
        EXPECT_GE(x[2 * i + 1], 0.4 - 1e-12) << i;
        EXPECT_LE(x[2 * i + 1], 3.6 + 1e-12) << i;
    }
    EXPECT_EQ(x[7], 2.0);
    run_to_end(w, s);
    EXPECT_TRUE(all_finite(w));
    // check says so.
    bool warned = false;
    for (const Advisory& a : advisories(s))
        warned |= a.warning && a.text.find("wider than the window") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(HardCases, CircleLargerThanWindowStaysFinite) {
    const Scene s = shipped("hard_huge_circle.toml");
    World w(s, 2);
    run_to_end(w, s);
    EXPECT_TRUE(all_finite(w));
    EXPECT_EQ(w.positions()[0], 2.0);
    EXPECT_EQ(w.positions()[1], 2.0);
}

// A run with contacts that blows up stops as one without: the velocity pass's write-back
// checks the centres it writes (with no window to hold the circle, the spring past its
// stability limit throws it out to 1e150 m within the run).
TEST(HardCases, RunawayWithContactsStops) {
    Scene s = shipped("hard_stiff_spring.toml");
    s.h = 2.01 / 99.0;
    CollisionDef c;
    c.window = false;
    s.collisions = c;
    try {
        run_scene(s, {});
        ADD_FAILURE() << "the run did not stop";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("particle 0 has a non-finite or runaway position"), std::string::npos)
            << e.what();
    }
}

// hard_stiff_spring.toml at hω = 1.98 stays bounded over 10⁴ steps; at 2.01 the run stops.
TEST(HardCases, StiffSpringNearStabilityLimit) {
    Scene s = shipped("hard_stiff_spring.toml");
    const RunSummary r = run_scene(s, {});
    EXPECT_NEAR(r.energy_final, r.energy_initial, 0.05 * r.energy_initial); // bounded, no growth
    s.h = 2.01 / 99.0;
    EXPECT_THROW(run_scene(s, {}), RunError);
}

// hard_energy_drift.toml: 10⁶ Verlet steps of a conservative system; the energy error stays
// at its O(h²) oscillation, with no drift.
TEST(HardCases, MillionStepEnergyDrift) {
    const Scene s = shipped("hard_energy_drift.toml");
    const RunSummary r = run_scene(s, {});
    EXPECT_EQ(r.steps, 1000000);
    // Stiffest hω ≈ 0.011: the shadow-energy oscillation is ~(hω)² ≈ 1e-4 of the energy scale
    // (spring energy ~1 J here); a drift would grow with the 10⁶ steps.
    EXPECT_NEAR(r.energy_final, r.energy_initial, 1e-3 * std::abs(r.energy_initial) + 1e-3);
}

// hard_staggered_damped.toml: the parasitic root grows through a damped run (docs/physics.md "Integrators").
TEST(HardCases, StaggeredDampedRunGrows) {
    const RunSummary r = run_scene(shipped("hard_staggered_damped.toml"), {});
    // The true energy decays as e^{-0.8 t} (to 1e-52 of its start at 150 s); staggered's grows
    // as e^{+0.8 t} from a parasitic seed of O(h²): far above where it started.
    EXPECT_GT(r.energy_final, 1e6 * r.energy_initial);
}

// The summary carries the collision statistics.
TEST(Collisions, SummaryHasOverlapStatistics) {
    const std::string j = summary_json(run_scene(shipped("head_on.toml"), {}));
    for (const char* key : {"\"max_overlap\"", "\"mean_overlap\"", "\"max_overlap_radius_fraction\"",
                            "\"mean_overlap_radius_fraction\"", "\"contacts\": 1", "\"kinetic_energy\""})
        EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
}

} // namespace
} // namespace vbx
