// verletbox against Box2D v3 on the same scene files, side by side in one run (docs/performance.md
// "Against Box2D v3"). A project of its own (bench/box2d_v3/CMakeLists.txt) over the installed
// verletbox package and a Box2D 3 build (find_package(box2d 3)): Debian 12 ships only Box2D
// 2.4.1, which `verletbox bench --box2d` uses, and the two cannot share one build (both are the
// CMake package `box2d`).
//
//   box2d_v3_bench [--frames N] [--threads N] [--repeat N] [--substeps N] [--vbx-substeps N]
//                  [--vbx-passes N] [--vbx-velocity-sweeps N] SCENE...
//
// Each repeat runs verletbox, then Box2D v3, on each scene (interleaved, so that a noisy spell of
// a shared machine hits both); one CSV row per run on stdout, and the median ratio per scene on
// stderr. Box2D v3 gets the scene's circles as dynamic bodies with rotation locked (verletbox's
// circles do not rotate), density such that the mass matches, the scene's friction, restitution
// and restitution threshold, the window as four static segments, the scene's gravity, sleep
// off, `--substeps` substeps a frame (Box2D's default, 4) and `--threads` workers. Overlaps
// are measured by verletbox's own overlap statistics on both engines' states; the settled energy is the mean
// kinetic energy over the last second of the run, per circle. verletbox runs the scene's
// substeps, or `--vbx-substeps` over the same frames (Scene::set_substeps), so that both engines
// can also be timed at one step count; `--vbx-passes` and `--vbx-velocity-sweeps` set its
// [collisions] `passes` and `velocity_sweeps` instead of the scene's (`verletbox bench` has the
// same three flags).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <box2d/box2d.h>

#include <verletbox/scene_load.h>
#include <verletbox/world.h>

namespace {

struct Row {
    double ms_per_frame, mean_overlap, max_overlap, energy_per_circle;
};

using Clock = std::chrono::steady_clock;

// The last second's frames: their mean kinetic energy per circle, read (outside the timed part)
// only in that second, as `verletbox bench` reads it. Reading it after every frame changed
// neither engine's time (docs/performance.md "At Box2D v3's step count").
struct SettledEnergy {
    int first_frame, seen = 0;
    double sum = 0.0;
    template <class Energy>
    void add(int frame, Energy&& kinetic_energy, std::size_t n) {
        if (frame < first_frame) return;
        sum += kinetic_energy() / static_cast<double>(n);
        ++seen;
    }
    double mean() const { return seen ? sum / seen : 0.0; }
};

int last_second_start(const vbx::Scene& s, int frames) {
    const int per_second = static_cast<int>(std::lround(1.0 / s.frame_interval()));
    return std::max(1, frames - per_second + 1);
}

// Only the stepping is timed; the energy is read outside the timed part.
Row run_verletbox(const vbx::Scene& s, int frames, unsigned threads) {
    vbx::World w(s, threads);
    SettledEnergy e{last_second_start(s, frames)};
    Clock::duration stepping{};
    for (int f = 1; f <= frames; ++f) {
        const auto t0 = Clock::now();
        w.step(s.substeps);
        stepping += Clock::now() - t0;
        e.add(
            f, [&] { return w.kinetic_energy(); }, w.size());
    }
    const vbx::OverlapStats o = w.overlap_stats();
    return {std::chrono::duration<double, std::milli>(stepping).count() / frames, o.mean_overlap, o.max_overlap,
            e.mean()};
}

Row run_box2d_v3(const vbx::Scene& s, int frames, int threads, int substeps) {
    b2WorldDef wd = b2DefaultWorldDef();
    const vbx::Vec2 g = s.forces.gravity.value_or(vbx::Vec2{0.0, 0.0});
    wd.gravity = {static_cast<float>(g.x), static_cast<float>(g.y)};
    wd.enableSleep = false;
    wd.workerCount = threads;
    if (s.collisions) wd.restitutionThreshold = static_cast<float>(s.collisions->restitution_threshold);
    const b2WorldId world = b2CreateWorld(&wd);

    const std::size_t n = s.particles.size();
    std::vector<b2BodyId> bodies(n);
    std::vector<double> mass(n);
    std::vector<std::uint8_t> fixed(n);
    for (std::size_t i = 0; i < n; ++i) {
        const vbx::ParticleDef& p = s.particles[i];
        b2BodyDef bd = b2DefaultBodyDef();
        bd.type = p.fixed ? b2_staticBody : b2_dynamicBody;
        using Coordinate = decltype(bd.position.x); // float, or double in a large-world build
        bd.position = {static_cast<Coordinate>(p.position.x), static_cast<Coordinate>(p.position.y)};
        bd.linearVelocity = {static_cast<float>(p.velocity.x), static_cast<float>(p.velocity.y)};
        bd.motionLocks.angularZ = true;
        bodies[i] = b2CreateBody(world, &bd);
        b2ShapeDef sd = b2DefaultShapeDef();
        sd.density = static_cast<float>(p.mass / (std::numbers::pi * p.radius * p.radius));
        sd.material.friction = static_cast<float>(p.friction);
        sd.material.restitution = static_cast<float>(p.restitution);
        const b2Circle circle{{0.0f, 0.0f}, static_cast<float>(p.radius)};
        b2CreateCircleShape(bodies[i], &sd, &circle);
        mass[i] = p.mass;
        fixed[i] = p.fixed;
    }
    if (s.collisions && s.collisions->window) {
        b2BodyDef bd = b2DefaultBodyDef();
        const b2BodyId walls = b2CreateBody(world, &bd);
        b2ShapeDef sd = b2DefaultShapeDef();
        sd.material.friction = static_cast<float>(s.collisions->wall_friction);
        sd.material.restitution = static_cast<float>(s.collisions->wall_restitution);
        const float w = static_cast<float>(s.width), h = static_cast<float>(s.height);
        const b2Vec2 corner[4] = {{0.0f, 0.0f}, {w, 0.0f}, {w, h}, {0.0f, h}};
        for (int k = 0; k < 4; ++k) {
            const b2Segment seg{corner[k], corner[(k + 1) % 4]};
            b2CreateSegmentShape(walls, &sd, &seg);
        }
    }

    std::vector<double> xy(2 * n);
    auto kinetic_energy = [&] {
        double e = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (fixed[i]) continue;
            const b2Vec2 v = b2Body_GetLinearVelocity(bodies[i]);
            e += 0.5 * mass[i] * (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y);
        }
        return e;
    };
    SettledEnergy e{last_second_start(s, frames)};
    Clock::duration stepping{};
    const float dt = static_cast<float>(s.frame_interval());
    for (int f = 1; f <= frames; ++f) {
        const auto t0 = Clock::now();
        b2World_Step(world, dt, substeps);
        stepping += Clock::now() - t0;
        e.add(f, kinetic_energy, n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const b2Pos p = b2Body_GetPosition(bodies[i]);
        xy[2 * i] = p.x;
        xy[2 * i + 1] = p.y;
    }
    b2DestroyWorld(world);
    // Box2D's end state as a verletbox world that is not stepped (positions-only contacts: a
    // world built with the velocity response would first separate the overlaps it measures).
    vbx::WorldDef at_end = s;
    for (std::size_t i = 0; i < n; ++i) at_end.particles[i].position = {xy[2 * i], xy[2 * i + 1]};
    at_end.collisions->response = vbx::ContactResponse::positions;
    const vbx::OverlapStats o = vbx::World(at_end).overlap_stats();
    return {std::chrono::duration<double, std::milli>(stepping).count() / frames, o.mean_overlap, o.max_overlap,
            e.mean()};
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

int usage() {
    std::fprintf(stderr,
                 "usage: box2d_v3_bench [--frames N] [--threads N] [--repeat N] [--substeps N] [--vbx-substeps N] "
                 "[--vbx-passes N] [--vbx-velocity-sweeps N] SCENE...\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    int frames = 600, threads = 1, repeat = 3, substeps = 4;
    int vbx_substeps = 0, vbx_passes = 0, vbx_sweeps = 0; // 0: the scene's
    std::vector<std::string> scenes;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        int* target = arg == "--frames"                ? &frames
                      : arg == "--threads"             ? &threads
                      : arg == "--repeat"              ? &repeat
                      : arg == "--substeps"            ? &substeps
                      : arg == "--vbx-substeps"        ? &vbx_substeps
                      : arg == "--vbx-passes"          ? &vbx_passes
                      : arg == "--vbx-velocity-sweeps" ? &vbx_sweeps
                                                       : nullptr;
        if (target) {
            if (a + 1 == argc) return usage();
            char* end = nullptr;
            const long v = std::strtol(argv[++a], &end, 10);
            if (*end != '\0' || v < 1 || v > 1000000) return usage();
            *target = static_cast<int>(v);
        } else if (arg.rfind("--", 0) == 0) {
            return usage();
        } else {
            scenes.push_back(arg);
        }
    }
    if (scenes.empty()) return usage();
    std::printf("engine,scene,particles,threads,frames,substeps,ms_per_frame,particle_substeps_per_s,mean_overlap,"
                "max_overlap,kinetic_energy_last_s_mean_per_circle\n");
    for (const std::string& file : scenes) {
        vbx::Scene s;
        try {
            s = vbx::load_scene_file(file);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return 2;
        }
        if (vbx_substeps > 0) s.set_substeps(vbx_substeps);
        if (!s.collisions) {
            std::fprintf(stderr, "%s: no [collisions]: nothing to compare\n", file.c_str());
            return 2;
        }
        if (vbx_passes > 0) s.collisions->passes = vbx_passes;
        if (vbx_sweeps > 0) s.collisions->velocity_sweeps = vbx_sweeps;
        const std::string name = file.substr(file.find_last_of('/') + 1);
        std::vector<double> ratio;
        for (int r = 0; r < repeat; ++r) {
            const Row v = run_verletbox(s, frames, static_cast<unsigned>(threads));
            const Row b = run_box2d_v3(s, frames, threads, substeps);
            const double n = static_cast<double>(s.particles.size());
            std::printf("verletbox,%s,%zu,%d,%d,%d,%.4f,%.4g,%.4g,%.4g,%.4g\n", name.c_str(), s.particles.size(),
                        threads, frames, s.substeps, v.ms_per_frame, n * s.substeps / (v.ms_per_frame * 1e-3),
                        v.mean_overlap, v.max_overlap, v.energy_per_circle);
            std::printf("box2d-v3,%s,%zu,%d,%d,%d,%.4f,%.4g,%.4g,%.4g,%.4g\n", name.c_str(), s.particles.size(),
                        threads, frames, substeps, b.ms_per_frame, n * substeps / (b.ms_per_frame * 1e-3),
                        b.mean_overlap, b.max_overlap, b.energy_per_circle);
            std::fflush(stdout);
            ratio.push_back(b.ms_per_frame / v.ms_per_frame);
        }
        std::fprintf(stderr, "%s: verletbox faster than Box2D v3 by %.2fx (median of %d, %d thread(s))\n", name.c_str(),
                     median(ratio), repeat, threads);
    }
    return 0;
}
