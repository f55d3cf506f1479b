#pragma once
// Throughput of a scene: frames of simulation timed on the wall clock, with the accuracy the
// run reached (overlaps, residual kinetic energy), so speed is always read next to error.
#include <cstdint>
#include <string>

#include "scene.h"

namespace vbx {

struct BenchRow {
    std::string scene;
    std::size_t particles = 0;
    unsigned threads = 1;
    std::int64_t frames = 0;
    double ms_per_frame = 0.0;
    double particle_substeps_per_s = 0.0;
    double mean_overlap = 0.0, max_overlap = 0.0; // m, at the end
    double kinetic_energy = 0.0;                  // J, at the end
};

/// Run `frames` frames (each the scene's substeps) on `threads` threads.
BenchRow bench_scene(const Scene& scene, std::int64_t frames, unsigned threads);

inline constexpr const char* kBenchHeader =
    "scene,particles,threads,frames,ms_per_frame,particle_substeps_per_s,mean_overlap,max_overlap,kinetic_energy";
std::string bench_csv_row(const BenchRow& row);

} // namespace vbx
