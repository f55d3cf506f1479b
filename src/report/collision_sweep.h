#pragma once
// A dense pile swept over substeps × relaxation passes, next to Box2D at its iteration counts
// (docs/performance.md "Speed against error"): speed against the error a pile shows, overlap left and kinetic energy
// left.
#include <span>
#include <string>
#include <vector>

#include <verletbox/scene.h>

#include "bench.h"
#include "work_precision.h"

namespace vbx {

struct CollisionSweepRow {
    BenchRow bench;               // engine, ms/frame, overlaps and kinetic energy at the end
    int substeps = 0, passes = 0; // verletbox: steps per frame, relaxation passes per step
    int velocity_iterations = 0;  // box2d
    bool warm_start = false;      // verletbox: with [collisions] warm_start
    RunStatus status = RunStatus::ok;
    bool pareto_overlap = false; // on the front of (ms/frame, mean overlap)
    bool pareto_energy = false;  // on the front of (ms/frame, kinetic energy over the last second)
};

struct CollisionSweepPlan {
    std::vector<int> substeps, passes, box2d_iterations;
    std::int64_t frames = 600;
    unsigned threads = 1; // verletbox's; Box2D 2.4.1 runs on one
    /// Each substep count once more at one pass with warm_start (docs/physics.md "Warm-started
    /// impulses"), where the pile's contacts allow it: the trade of its cost against rest.
    bool warm_start_rows = true;
};

/// Every combination, in plan order: verletbox rows first (the warm-started ones after the
/// others), then Box2D's. The frame interval
/// stays the scene's, so h = interval / substeps.
std::vector<CollisionSweepRow> collision_sweep(const Scene& pile, const CollisionSweepPlan& plan);

/// Marks the rows no other row beats on both time and error (diverged rows take no part).
void mark_pareto_fronts(std::vector<CollisionSweepRow>& rows);

} // namespace vbx
