#include "bench.h"

#include <chrono>

#include <fmt/format.h>

#include "box2d_reference.h"
#include "world.h"

namespace vbx {

BenchRow bench_scene(const Scene& scene, std::int64_t frames, unsigned threads) {
    World world(scene, threads);
    const std::int64_t steps = frames * scene.substeps;
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < steps; ++k) world.step();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    BenchRow r;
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
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t f = 0; f < frames; ++f) world.step_frame();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    BenchRow r;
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
    return fmt::format("{},{},{},{},{:.4f},{:.4g},{:.4g},{:.4g},{:.6g}", r.scene, r.particles, r.threads, r.frames,
                       r.ms_per_frame, r.particle_substeps_per_s, r.mean_overlap, r.max_overlap, r.kinetic_energy);
}

} // namespace vbx
