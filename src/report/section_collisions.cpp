// Report section: the collision sweep of a pile (pile_5k, or the scene of --collisions) against
// Box2D 2.4.1, with its Pareto fronts.
#include <algorithm>
#include <cmath>
#include <set>

#include "report_sections.h"

namespace vbx::report {

namespace {

std::string body(const ReportFolder& out, const Scene& pile, const Plan& plan, std::ostream* progress) {
    std::vector<CollisionSweepRow> rows = collision_sweep(pile, plan.collisions);
    if (progress) *progress << "report: collisions (" << rows.size() << " runs)\n";
    auto label = [](const CollisionSweepRow& r) {
        return r.bench.engine == "box2d" ? fmt::format("Box2D vi={}", r.velocity_iterations)
                                         : fmt::format("{}x{}{}", r.substeps, r.passes, r.warm_start ? " warm" : "");
    };
    std::string csv =
        "engine,substeps,passes,velocity_iterations,frames,ms_per_frame,mean_overlap,max_overlap,"
        "kinetic_energy,status,pareto_overlap,pareto_energy,label,kinetic_energy_last_s_mean,warm_start\n";
    std::string md =
        "| engine | substeps × passes / velocity iterations | ms/frame | mean overlap (m) | max overlap (m) "
        "| kinetic energy at the end (J) | mean over the last second (J) | Pareto: overlap | energy (last second) "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
        csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.bench.engine, r.substeps, r.passes,
                           r.velocity_iterations, r.bench.frames, csv_number(r.bench.ms_per_frame),
                           csv_number(r.bench.mean_overlap), csv_number(r.bench.max_overlap),
                           csv_number(r.bench.kinetic_energy), run_status_name(r.status), int(r.pareto_overlap),
                           int(r.pareto_energy), label(r), csv_number(r.bench.kinetic_energy_last_s_mean),
                           int(r.warm_start));
        md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.bench.engine, label(r),
                          md_number(r.bench.ms_per_frame), md_number(r.bench.mean_overlap),
                          md_number(r.bench.max_overlap), md_number(r.bench.kinetic_energy),
                          md_number(r.bench.kinetic_energy_last_s_mean), r.pareto_overlap ? "●" : "",
                          r.pareto_energy ? "●" : "");
    }
    out.write("collisions.csv", csv);
    auto front_csv = [&](bool CollisionSweepRow::*flag, const std::string& name) {
        std::vector<const CollisionSweepRow*> f;
        for (const auto& r : rows)
            if (r.*flag) f.push_back(&r);
        std::sort(f.begin(), f.end(), [](auto* a, auto* b) { return a->bench.ms_per_frame < b->bench.ms_per_frame; });
        std::string s = "ms_per_frame,mean_overlap,kinetic_energy_last_s_mean\n";
        for (auto* r : f)
            s += fmt::format("{},{},{}\n", csv_number(r->bench.ms_per_frame), csv_number(r->bench.mean_overlap),
                             csv_number(r->bench.kinetic_energy_last_s_mean));
        out.write(name, s);
    };
    front_csv(&CollisionSweepRow::pareto_overlap, "collisions_front_overlap.csv");
    front_csv(&CollisionSweepRow::pareto_energy, "collisions_front_energy.csv");
    auto plot = [&](const std::string& name, int col, const std::string& ylabel, const std::string& front) {
        const std::string y = std::to_string(col);
        return out.plot(
            name,
            fmt::format(
                "set logscale xy\nset format y \"1e%T\"\nset key outside right top\nset grid\n"
                "set title {}\nset xlabel \"ms per frame ({} thread for verletbox; Box2D runs on one)\"\n"
                "set ylabel {}\n",
                gp_string(fmt::format("{}, {} frames: {} against time", pile.source, plan.collisions.frames, ylabel)),
                plan.collisions.threads, gp_string(ylabel)) +
                join_plot({series("collisions.csv", 1, "verletbox", "$6 : NaN):" + y, "points pt 7 ps 1.5",
                                  "verletbox (substeps x passes)"),
                           series("collisions.csv", 1, "verletbox", "$6 : NaN):" + y + ":(strcol(13))",
                                  "labels offset 0,1 font ',8'", ""),
                           series("collisions.csv", 1, "box2d", "$6 : NaN):" + y, "points pt 5 ps 1.5",
                                  "Box2D 2.4.1 (velocity iterations)"),
                           series("collisions.csv", 1, "box2d", "$6 : NaN):" + y + ":(strcol(13))",
                                  "labels left rotate by 30 offset 0.8,0.4 font ',8'", ""),
                           fmt::format("{} every ::1 using 1:{} with steps lw 2 lc rgb 'black' title 'Pareto front'",
                                       gp_string(front), col == 7 ? 2 : 3)}));
    };
    const std::string p1 = plot("collisions_overlap", 7, "mean overlap (m)", "collisions_front_overlap.csv");
    const std::string p2 =
        plot("collisions_energy", 14, "kinetic energy, mean over the last second (J)", "collisions_front_energy.csv");
    return md + fmt::format("\nCSV: [`collisions.csv`](collisions.csv).\n\n![overlap against time]({})\n"
                            "![kinetic energy against time]({})\n\n",
                            p1, p2);
}

} // namespace

std::string collision_section(Context& ctx) {
    const ReportFolder& out = ctx.out;
    [[maybe_unused]] const Plan& plan = ctx.plan;
    const Scene& pile = ctx.pile;
    std::string md = fmt::format(
        "## Collisions\n\n`{}` ({} circles) for {} frames at each substeps × "
        "passes, each substep count once more at one pass with `warm_start` (\"warm\"), and Box2D 2.4.1 at each "
        "velocity-iteration count (position iterations {}, continuous collision {}). "
        "Overlaps and kinetic energy are read at the end. A row is on the Pareto front when no other row is both "
        "faster and closer (mean overlap, or kinetic energy left).\n\n",
        pile.source, pile.particles.size(), plan.collisions.frames, pile.box2d.position_iterations,
        pile.box2d.continuous ? "on" : "off");
    return md + body(out, ctx.pile, plan, ctx.progress);
}

} // namespace vbx::report
