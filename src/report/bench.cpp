#include "bench.h"

#include <algorithm>
#include <cmath>

#include <chrono>

#include <fmt/format.h>

#include "simulation.h"

#include <verletbox/world.h>

#include "box2d_reference.h"

namespace vbx {

namespace {
// The frames of the run's last second (kSettleWindow), at least one.
std::int64_t settle_frames(const Scene& s, std::int64_t frames) {
    return std::clamp<std::int64_t>(std::llround(kSettleWindow / s.frame_interval()), 1, frames);
}
} // namespace

BenchRow bench_scene(const Scene& scene, std::int64_t frames, unsigned threads) {
    World world(scene, threads);
    const std::int64_t steps = frames * scene.substeps;
    const std::int64_t settled_from = frames - settle_frames(scene, frames);
    double seconds = 0.0, ke_sum = 0.0;
    for (std::int64_t f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < scene.substeps; ++k) world.step();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (f >= settled_from) ke_sum += world.kinetic_energy(); // not timed
    }
    BenchRow r;
    r.kinetic_energy_last_s_mean = ke_sum / static_cast<double>(frames - settled_from);
    r.scene = scene.source;
    r.particles = world.size();
    r.threads = world.threads();
    r.frames = frames;
    r.ms_per_frame = 1e3 * seconds / static_cast<double>(frames);
    r.particle_substeps_per_s = static_cast<double>(world.size()) * static_cast<double>(steps) / seconds;
    const OverlapStats o = world.overlap_stats();
    r.mean_overlap = o.mean_overlap;
    r.max_overlap = o.max_overlap;
    r.kinetic_energy = world.kinetic_energy();
    return r;
}

BenchRow bench_box2d(const Scene& scene, std::int64_t frames) {
    Box2dWorld world(scene);
    const std::int64_t settled_from = frames - settle_frames(scene, frames);
    double seconds = 0.0, ke_sum = 0.0;
    for (std::int64_t f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        world.step_frame();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (f >= settled_from) ke_sum += world.kinetic_energy(); // not timed
    }
    BenchRow r;
    r.kinetic_energy_last_s_mean = ke_sum / static_cast<double>(frames - settled_from);
    r.engine = "box2d";
    r.scene = scene.source;
    r.particles = world.size();
    r.threads = 1;
    r.frames = frames;
    r.ms_per_frame = 1e3 * seconds / static_cast<double>(frames);
    r.particle_substeps_per_s =
        static_cast<double>(world.size()) * static_cast<double>(frames * scene.box2d.substeps) / seconds;
    const OverlapStats o = world.overlap_stats();
    r.mean_overlap = o.mean_overlap;
    r.max_overlap = o.max_overlap;
    r.kinetic_energy = world.kinetic_energy();
    return r;
}

std::string bench_csv_row(const BenchRow& r) {
    return fmt::format("{},{},{},{},{:.4f},{:.4g},{:.4g},{:.4g},{:.6g},{:.6g}", r.scene, r.particles, r.threads,
                       r.frames, r.ms_per_frame, r.particle_substeps_per_s, r.mean_overlap, r.max_overlap,
                       r.kinetic_energy, r.kinetic_energy_last_s_mean);
}

} // namespace vbx
