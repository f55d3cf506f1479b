#include "collision_sweep.h"

#include <limits>

#include <verletbox/errors.h>

namespace vbx {

std::vector<CollisionSweepRow> collision_sweep(const Scene& pile, const CollisionSweepPlan& plan) {
    std::vector<CollisionSweepRow> rows;
    auto run = [&](int s, int p, bool warm) {
        Scene scene = pile;
        scene.set_substeps(s);
        if (scene.collisions) scene.collisions->passes = p, scene.collisions->warm_start = warm; // as labelled
        CollisionSweepRow r;
        r.substeps = s;
        r.passes = p;
        r.warm_start = warm;
        try {
            r.bench = bench_scene(scene, plan.frames, plan.threads);
        } catch (const RunError&) {
            r.status = RunStatus::diverged;
            r.bench.scene = pile.source;
            r.bench.frames = plan.frames;
            r.bench.ms_per_frame = r.bench.mean_overlap = r.bench.max_overlap = r.bench.kinetic_energy =
                r.bench.kinetic_energy_last_s_mean = std::numeric_limits<double>::quiet_NaN();
        }
        rows.push_back(r);
    };
    for (int s : plan.substeps)
        for (int p : plan.passes) run(s, p, false);
    const CollisionDef* c = pile.collisions ? &*pile.collisions : nullptr;
    const bool warm_allowed = c && c->mode == RelaxMode::gauss_seidel && c->broad_phase == BroadPhase::grid &&
                              c->response == ContactResponse::velocity;
    if (plan.warm_start_rows && warm_allowed)
        for (int s : plan.substeps) run(s, 1, true);
    for (int vi : plan.box2d_iterations) {
        Scene scene = pile;
        scene.box2d.velocity_iterations = vi;
        CollisionSweepRow r;
        r.velocity_iterations = vi;
        r.bench = bench_box2d(scene, plan.frames);
        rows.push_back(r);
    }
    mark_pareto_fronts(rows);
    return rows;
}

void mark_pareto_fronts(std::vector<CollisionSweepRow>& rows) {
    auto front = [&](auto error, bool CollisionSweepRow::*flag) {
        for (CollisionSweepRow& r : rows) {
            r.*flag = false;
            if (r.status == RunStatus::diverged) continue;
            bool beaten = false;
            for (const CollisionSweepRow& o : rows) {
                if (&o == &r || o.status == RunStatus::diverged) continue;
                const bool no_worse = o.bench.ms_per_frame <= r.bench.ms_per_frame && error(o) <= error(r);
                const bool better = o.bench.ms_per_frame < r.bench.ms_per_frame || error(o) < error(r);
                beaten |= no_worse && better;
            }
            r.*flag = !beaten;
        }
    };
    front([](const CollisionSweepRow& r) { return r.bench.mean_overlap; }, &CollisionSweepRow::pareto_overlap);
    // The settled figure: one instant of a pile swings 10–100× within seconds.
    front([](const CollisionSweepRow& r) { return r.bench.kinetic_energy_last_s_mean; },
          &CollisionSweepRow::pareto_energy);
}

} // namespace vbx
