#pragma once
// Throughput of a scene: frames of simulation timed on the wall clock, with the accuracy the
// run reached (overlaps, residual kinetic energy), so speed is always read next to error.
#include <cstdint>
#include <string>

#include <verletbox/scene.h>

namespace vbx {

struct BenchRow {
    std::string engine = "verletbox";
    std::string scene;
    std::size_t particles = 0;
    unsigned threads = 1;
    std::int64_t frames = 0;
    double ms_per_frame = 0.0;
    double particle_substeps_per_s = 0.0;
    double mean_overlap = 0.0, max_overlap = 0.0; // m, at the end
    double kinetic_energy = 0.0;                  // J, at the end
    double kinetic_energy_last_s_mean = 0.0;      // J, mean over the frames of the last second (untimed)
};

/// Run `frames` frames (each the scene's substeps) on `threads` threads.
BenchRow bench_scene(const Scene& scene, std::int64_t frames, unsigned threads);
/// The same frames in Box2D 2.4.1 (one thread; scene.box2d's steps and iterations).
BenchRow bench_box2d(const Scene& scene, std::int64_t frames);

inline constexpr const char* kBenchHeader =
    "scene,particles,threads,frames,ms_per_frame,particle_substeps_per_s,mean_overlap,max_overlap,kinetic_energy,"
    "kinetic_energy_last_s_mean";
std::string bench_csv_row(const BenchRow& row);
/// With --box2d the CSV gains a first column, `engine`.
inline constexpr const char* kBenchEngineHeader = "engine,scene,particles,threads,frames,ms_per_frame,particle_"
                                                  "substeps_per_s,mean_overlap,max_overlap,kinetic_energy,"
                                                  "kinetic_energy_last_s_mean";

} // namespace vbx
