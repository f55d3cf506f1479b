// `verletbox report`: each section measures, writes its CSVs and plots, and returns the
// Markdown that index.md embeds them with.
#include "report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include <verletbox/scene_load.h>

#include "collision_sweep.h"
#include "report_files.h"
#include "stability.h"
#include "work_precision.h"

namespace vbx {

namespace {

struct Plan {
    std::vector<double> hs;            // the geometric sweep of h, s
    int repeats = 5;                   // timed runs per row (the minimum is kept)
    std::int64_t long_steps = 1000000; // the energy runs
    int energy_samples = 300;
    CollisionSweepPlan collisions;
};

Plan plan_for(bool quick) {
    Plan p;
    // h = 2 … 2^-finest: fine enough that Euler's O(h) error gets into its asymptotic range.
    const int finest = quick ? 13 : 14;
    for (int k = -1; k <= finest; ++k) p.hs.push_back(std::ldexp(1.0, -k));
    p.repeats = quick ? 2 : 5;
    p.long_steps = quick ? 10000 : 1000000;
    if (quick)
        p.collisions = {{1, 4, 16}, {1, 4}, {4, 16}, 60, 1};
    else
        // 1800 frames (30 s): pile_5k has settled, so the last second's kinetic energy is a
        // property of the settings, not of an avalanche in progress.
        p.collisions = {{1, 2, 4, 8, 16}, {1, 2, 4, 8}, {4, 6, 8, 12, 16}, 1800, 1};
    return p;
}

constexpr const char* kReferenceScenes[] = {"projectile", "spring", "damped_spring", "pendulum_10", "pendulum_170"};
constexpr double kTableH = 1.0 / 128.0; // the step the tables quote errors and times at

const char* unit_of(const ReferenceProblem& p) { return p.scene.pendulum ? "rad" : "m"; }

/// gnuplot: one `plot` clause per series, selecting rows whose column `col` equals `value`.
std::string series(const std::string& file, int col, const std::string& value, const std::string& using_xy,
                   const std::string& style, const std::string& title) {
    return fmt::format("{} every ::1 using (strcol({}) eq {} ? {} with {} {}", gp_string(file), col, gp_string(value),
                       using_xy, style, title.empty() ? "notitle" : "title " + gp_string(title));
}

std::string join_plot(const std::vector<std::string>& clauses) {
    std::string s = "plot ";
    for (std::size_t i = 0; i < clauses.size(); ++i) s += (i ? ", \\\n     " : "") + clauses[i];
    return s + "\n";
}

const WorkPrecisionRow* row_at(const std::vector<WorkPrecisionRow>& rows, const std::string& label, double h) {
    for (const auto& r : rows)
        if (r.integrator == label && r.h == h) return &r;
    return nullptr;
}

// --- work–precision ------------------------------------------------------------------------------

struct ProblemResults {
    ReferenceProblem problem;
    Suitability suit;
    std::vector<WorkPrecisionRow> rows;
    std::map<std::string, OrderFit> fits;
};

std::string work_precision_csv(const std::vector<WorkPrecisionRow>& rows) {
    std::string s = "problem,integrator,h,h_omega,steps,status,final_error,max_error,max_energy_error,force_evals,"
                    "wall_s,repeats\n";
    for (const auto& r : rows)
        s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.problem, r.integrator, csv_number(r.h),
                         csv_number(r.h_omega), r.steps, run_status_name(r.status), csv_number(r.final_error),
                         csv_number(r.max_error), csv_number(r.max_energy_error), r.force_evals,
                         csv_number(r.wall_seconds), r.repeats);
    return s;
}

std::string fit_label(const IntegratorChoice& c, const OrderFit& f) {
    if (f.order) return fmt::format("{} (p = {:.2f})", c.label, *f.order);
    return c.label + (f.note.rfind("exact", 0) == 0 ? " (exact to rounding)" : " (no fit)");
}

std::string work_precision_section(const ReportFolder& out, ProblemResults& pr, const Plan& plan,
                                   std::ostream* progress) {
    const ReferenceProblem& p = pr.problem;
    for (const IntegratorChoice& c : pr.suit.run) {
        for (double h : plan.hs) pr.rows.push_back(measure_work_precision(p, c, h, plan.repeats));
        std::vector<WorkPrecisionRow> mine;
        for (const auto& r : pr.rows)
            if (r.integrator == c.label) mine.push_back(r);
        pr.fits[c.label] = fit_order(mine, p.scale);
    }
    if (progress) *progress << "report: work-precision " << p.name << " (" << pr.rows.size() << " runs)\n";
    const std::string csv = "wp_" + p.name + ".csv";
    out.write(csv, work_precision_csv(pr.rows));

    std::vector<std::string> by_h, by_time;
    for (const IntegratorChoice& c : pr.suit.run) {
        by_h.push_back(series(csv, 2, c.label, "$3 : NaN):8", "linespoints", fit_label(c, pr.fits[c.label])));
        by_time.push_back(series(csv, 2, c.label, "$11 : NaN):8", "linespoints", c.label));
    }
    by_h.push_back(series(csv, 6, "unstable", "$3 : NaN):8", "points pt 6 ps 2 lc rgb 'black'", "unstable (ρ > 1)"));
    by_h.push_back(
        series(csv, 6, "diverged", "$3 : NaN):(1e3)", "points pt 2 ps 2 lc rgb 'red'", "diverged (drawn at 1e3)"));
    const std::string common = "set logscale xy\nset format x \"1e%T\"\nset format y \"1e%T\"\n"
                               "set key outside right top\nset grid\n";
    const std::string h_png = out.plot(
        "wp_h_" + p.name, common +
                              fmt::format("set title {}\nset xlabel \"h (s)\"\nset ylabel \"max error ({})\"\n",
                                          gp_string(p.name + ": max error over the run against h"), unit_of(p)) +
                              join_plot(by_h));
    const std::string t_png =
        out.plot("wp_time_" + p.name,
                 common +
                     fmt::format("set title {}\nset xlabel \"wall time of the run (s, minimum of {} repeats)\"\n"
                                 "set ylabel \"max error ({})\"\n",
                                 gp_string(p.name + ": work-precision"), plan.repeats, unit_of(p)) +
                     join_plot(by_time));

    std::string md = fmt::format("### {}\n\n`scenes/{}.toml`, {} s; truth: {}. Errors in {}, ", p.name, p.name,
                                 p.scene.duration, p.description(), unit_of(p));
    md += fmt::format("CSV: [`{}`]({}).\n\n", csv, csv);
    md += fmt::format("| integrator | order (theory) | fitted order (h range) | max error at h = 1/128 | max energy "
                      "error | force evals | wall time |\n|---|---|---|---|---|---|---|\n");
    for (const IntegratorChoice& c : pr.suit.run) {
        const OrderFit& f = pr.fits[c.label];
        const WorkPrecisionRow* r = row_at(pr.rows, c.label, kTableH);
        // A fit more than 0.1 from theory is flagged, not hidden: its range is not yet asymptotic
        // (or already at rounding) for that problem.
        const bool off = f.order && std::abs(*f.order - expected_order(c)) > 0.1;
        const std::string fitted =
            f.order ? fmt::format("{:.3f} ({:.3g}–{:.3g} s){}", *f.order, f.h_min, f.h_max,
                                  off ? " **more than 0.1 from theory: not asymptotic in this h range**" : "")
                    : f.note;
        md += fmt::format("| {} | {} | {} | {} | {} | {} | {} µs |\n", c.label, expected_order(c), fitted,
                          md_number(r->max_error), md_number(r->max_energy_error), r->force_evals,
                          md_number(1e6 * r->wall_seconds));
    }
    for (const auto& [label, why] : pr.suit.skipped)
        md += fmt::format("| {} | — | not run: {} | | | | |\n", label, why);
    md += fmt::format("\n![error against h]({})\n![error against wall time]({})\n\n", h_png, t_png);
    return md;
}

// --- Verlet start ----------------------------------------------------------------------------------

std::string verlet_start_section(const ReportFolder& out, const std::vector<ProblemResults>& all) {
    std::string csv = "problem,start,integrator,expected_order,fitted_order,max_error_h_1_128,period_error_h_0.01,"
                      "period_error_h_0.001\n";
    std::string md = "| problem | start | integrator | fitted order | max error at h = 1/128 | first-crossing period "
                     "error, h = 0.01 | h = 0.001 |\n|---|---|---|---|---|---|---|\n";
    std::vector<std::string> clauses;
    for (const ProblemResults& pr : all) {
        for (const IntegratorChoice& c : pr.suit.run) {
            const bool verlet = c.method == Method::verlet || c.method == Method::verlet_pc;
            if (!verlet) continue;
            const OrderFit& f = pr.fits.at(c.label);
            const WorkPrecisionRow* r = row_at(pr.rows, c.label, kTableH);
            double e2 = std::nan(""), e3 = std::nan("");
            if (pr.problem.scene.pendulum) {
                const double exact = pendulum_period_exact(pr.problem.scene.pendulum->length,
                                                           pr.problem.scene.pendulum->g, pr.problem.pendulum.theta0);
                e2 = first_crossing_period(pr.problem, c, 0.01) - exact;
                e3 = first_crossing_period(pr.problem, c, 0.001) - exact;
            }
            const std::string start(verlet_start_name(c.start));
            csv += fmt::format("{},{},{},{},{},{},{},{}\n", pr.problem.name, start, c.label, expected_order(c),
                               f.order ? csv_number(*f.order) : "nan", csv_number(r->max_error), csv_number(e2),
                               csv_number(e3));
            md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", pr.problem.name, start, c.label,
                              f.order ? fmt::format("{:.3f}", *f.order) : f.note, md_number(r->max_error),
                              pr.problem.scene.pendulum ? md_number(e2) + " s" : "",
                              pr.problem.scene.pendulum ? md_number(e3) + " s" : "");
            const std::string file = "wp_" + pr.problem.name + ".csv";
            clauses.push_back(series(file, 2, c.label, "$3 : NaN):($8/" + csv_number(pr.problem.scale) + ")",
                                     c.start == VerletStart::slides ? "linespoints dt 2" : "linespoints",
                                     pr.problem.name + ": " + c.label));
        }
    }
    out.write("verlet_start.csv", csv);
    const std::string png = out.plot(
        "verlet_start", "set logscale xy\nset format x \"1e%T\"\nset format y \"1e%T\"\n"
                        "set key outside right top\nset grid\nset title \"Verlet start: slides' x1 = x0 + h v0 "
                        "(dashed) against x1 = x0 + h v0 + h²/2 a0\"\nset xlabel \"h (s)\"\n"
                        "set ylabel \"max error / size of the motion\"\n" +
                            join_plot(clauses));
    return md + fmt::format("\nCSV: [`verlet_start.csv`](verlet_start.csv).\n\n![Verlet start]({})\n\n", png);
}

// --- long energy runs ------------------------------------------------------------------------------

std::string energy_section(const ReportFolder& out, const std::vector<ProblemResults>& all, const Plan& plan,
                           std::ostream* progress) {
    std::string md = fmt::format("| problem | h (s) | integrator | status | steps run | energy error at the end | "
                                 "max energy error |\n|---|---|---|---|---|---|---|\n");
    std::string summary = "problem,integrator,h,steps_asked,steps_done,status,final_energy_error,max_energy_error\n";
    std::string plots;
    for (const ProblemResults& pr : all) {
        const ReferenceProblem& p = pr.problem;
        std::string csv = "problem,integrator,h,step,t,energy_error,status\n";
        std::vector<std::string> clauses;
        const std::string file = "energy_" + p.name + ".csv";
        for (const IntegratorChoice& c : pr.suit.run) {
            const EnergyRun e = long_energy_run(p, c, p.scene.h, plan.long_steps, plan.energy_samples);
            double worst = 0.0;
            for (const EnergySample& s : e.samples) {
                csv += fmt::format("{},{},{},{},{},{},{}\n", p.name, c.label, csv_number(e.h), s.step, csv_number(s.t),
                                   csv_number(s.energy_error), run_status_name(e.status));
                worst = std::max(worst, s.energy_error);
            }
            const double last = e.samples.empty() ? std::nan("") : e.samples.back().energy_error;
            summary += fmt::format("{},{},{},{},{},{},{},{}\n", p.name, c.label, csv_number(e.h), e.steps_asked,
                                   e.steps_done, run_status_name(e.status), csv_number(last), csv_number(worst));
            md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.name, e.h, c.label, run_status_name(e.status),
                              e.steps_done, md_number(last), md_number(worst));
            clauses.push_back(series(file, 2, c.label, "$5 : NaN):6", "lines", c.label));
        }
        out.write(file, csv);
        const std::string png = out.plot(
            "energy_" + p.name,
            fmt::format("set logscale xy\nset format x \"1e%T\"\nset format y \"1e%T\"\nset key outside "
                        "right top\nset grid\nset title {}\nset xlabel \"t (s)\"\nset ylabel \"|E - E_exact| / E_0 "
                        "(max since the previous sample)\"\n",
                        gp_string(fmt::format("{}: energy error over {} steps of h = {} s", p.name, plan.long_steps,
                                              p.scene.h))) +
                join_plot(clauses));
        plots += fmt::format("![energy error, {}]({})\n", p.name, png);
        if (progress) *progress << "report: energy run " << p.name << "\n";
    }
    out.write("energy_runs.csv", summary);
    return md + "\nCSV: [`energy_runs.csv`](energy_runs.csv) (one row per run), `energy_<problem>.csv` (samples).\n\n" +
           plots + "\n";
}

// --- stability map ---------------------------------------------------------------------------------

std::string stability_section(const ReportFolder& out, const std::vector<ProblemResults>& all) {
    std::string csv = "problem,zeta,integrator,measured_h_omega,theory_h_omega,relative_difference,stable_again_from,"
                      "plain_run_h_omega\n";
    std::string curve = "problem,zeta,integrator,h_omega,rho_measured,rho_theory\n";
    std::string md = "| problem | ζ | integrator | largest stable hω, measured | theory | difference | stable again "
                     "from hω (up to 6) | plain runs |\n|---|---|---|---|---|---|---|---|\n";
    std::string plots;
    for (const ProblemResults& pr : all) {
        const ReferenceProblem& p = pr.problem;
        if (p.truth != ReferenceProblem::Truth::oscillator) continue;
        std::vector<std::string> clauses;
        std::set<Method> done;
        for (const IntegratorChoice& c : pr.suit.run) {
            if (!done.insert(c.method).second) continue; // the start does not change the map
            const double measured = measured_stability_limit(c.method, p.zeta);
            const double theory = theory_stability_limit(c.method, p.zeta);
            const double rel = theory > 0.0 ? (measured - theory) / theory : std::nan("");
            const std::string name(method_name(c.method));
            // The stable set need not be one interval: verlet-pc on the damped spring is stable
            // again near hω = 4 (its Jury condition (X² + 4ζX)(1 - ζX) < 4 holds again there).
            double again = std::nan("");
            for (double x = measured + 0.005; x <= 6.0; x += 0.005)
                if (measured_spectral_radius(c.method, x, p.zeta) <= 1.0 + kStabilityTolerance) {
                    again = x;
                    break;
                }
            const double by_runs = run_stability_limit(c.method, p.zeta);
            csv += fmt::format("{},{},{},{},{},{},{},{}\n", p.name, p.zeta, name, csv_number(measured),
                               csv_number(theory), csv_number(rel), csv_number(again), csv_number(by_runs));
            md +=
                fmt::format("| {} | {} | {} | {} | {} | {} | {} | {:.4f} |\n", p.name, p.zeta, name,
                            fmt::format("{:.6f}", measured), theory > 0.0 ? fmt::format("{:.6f}", theory) : "none (0)",
                            theory > 0.0 ? fmt::format("{:+.1e}", rel)
                                         : fmt::format("unstable for every hω ≥ {:.1e} (resolution)", measured),
                            std::isnan(again) ? "" : fmt::format("{:.3f}", again), by_runs);
            for (int k = 1; k <= 400; ++k) {
                const double x = 0.01 * k;
                curve += fmt::format("{},{},{},{},{},{}\n", p.name, p.zeta, name, csv_number(x),
                                     csv_number(measured_spectral_radius(c.method, x, p.zeta)),
                                     csv_number(theory_spectral_radius(c.method, x, p.zeta)));
            }
            clauses.push_back(fmt::format("{} every ::1 using ((strcol(1) eq {} && strcol(3) eq {}) ? $4 : NaN):5 "
                                          "with lines lw 2 title {}",
                                          gp_string("stability_curve.csv"), gp_string(p.name), gp_string(name),
                                          gp_string(name)));
        }
        clauses.push_back("1 with lines dt 2 lc rgb 'black' title 'ρ = 1'");
        plots += fmt::format(
            "![spectral radius, {}]({})\n", p.name,
            out.plot("stability_" + p.name,
                     fmt::format("set yrange [0.4:1.6]\nset xrange [0:4]\nset key outside right top\nset grid\n"
                                 "set title {}\nset xlabel \"h ω\"\nset ylabel \"spectral radius ρ of one step\"\n",
                                 gp_string(fmt::format("{} (ζ = {}): stable where ρ ≤ 1", p.name, p.zeta))) +
                         join_plot(clauses)));
    }
    out.write("stability.csv", csv);
    out.write("stability_curve.csv", curve);
    return md +
           "\nCSV: [`stability.csv`](stability.csv), [`stability_curve.csv`](stability_curve.csv) (ρ against hω, "
           "measured and theory).\n\n" +
           plots + "\n";
}

// --- collisions ------------------------------------------------------------------------------------

std::string collision_section(const ReportFolder& out, const Scene& pile, const Plan& plan, std::ostream* progress) {
    std::vector<CollisionSweepRow> rows = collision_sweep(pile, plan.collisions);
    if (progress) *progress << "report: collisions (" << rows.size() << " runs)\n";
    auto label = [](const CollisionSweepRow& r) {
        return r.bench.engine == "box2d" ? fmt::format("Box2D vi={}", r.velocity_iterations)
                                         : fmt::format("{}x{}", r.substeps, r.passes);
    };
    std::string csv = "engine,substeps,passes,velocity_iterations,frames,ms_per_frame,mean_overlap,max_overlap,"
                      "kinetic_energy,status,pareto_overlap,pareto_energy,label,kinetic_energy_last_s_mean\n";
    std::string md =
        "| engine | substeps × passes / velocity iterations | ms/frame | mean overlap (m) | max overlap (m) "
        "| kinetic energy at the end (J) | mean over the last second (J) | Pareto: overlap | energy (last second) "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
        csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.bench.engine, r.substeps, r.passes,
                           r.velocity_iterations, r.bench.frames, csv_number(r.bench.ms_per_frame),
                           csv_number(r.bench.mean_overlap), csv_number(r.bench.max_overlap),
                           csv_number(r.bench.kinetic_energy), run_status_name(r.status), int(r.pareto_overlap),
                           int(r.pareto_energy), label(r), csv_number(r.bench.kinetic_energy_last_s_mean));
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

void write_report(const ReportOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    // Every scene is read before anything is written: a bad one leaves no folder behind.
    std::vector<ProblemResults> all;
    for (const char* name : kReferenceScenes) {
        ProblemResults pr{reference_problem(load_scene_file(o.scenes_dir + "/" + name + ".toml")), {}, {}, {}};
        pr.suit = suitable_integrators(pr.problem);
        all.push_back(std::move(pr));
    }
    const Scene pile = load_scene_file(o.scenes_dir + "/pile_5k.toml");
    const ReportFolder out(o.out_dir);
    const Plan plan = plan_for(o.quick);
    const BuildStamp stamp = build_stamp();
    std::string wp;
    for (ProblemResults& pr : all) wp += work_precision_section(out, pr, plan, o.progress);
    std::string orders = "problem,integrator,expected_order,fitted_order,points,h_min,h_max,note\n";
    for (const ProblemResults& pr : all)
        for (const IntegratorChoice& c : pr.suit.run) {
            const OrderFit& f = pr.fits.at(c.label);
            orders += fmt::format("{},{},{},{},{},{},{},{}\n", pr.problem.name, c.label, expected_order(c),
                                  f.order ? csv_number(*f.order) : "nan", f.points, csv_number(f.h_min),
                                  csv_number(f.h_max), f.note);
        }
    out.write("orders.csv", orders);
    std::string skipped = "problem,integrator,reason\n";
    for (const ProblemResults& pr : all)
        for (const auto& [label, why] : pr.suit.skipped)
            skipped += fmt::format("{},{},\"{}\"\n", pr.problem.name, label, why);
    out.write("not_run.csv", skipped);

    const std::string starts = verlet_start_section(out, all);
    const std::string stability = stability_section(out, all);
    const std::string energy = energy_section(out, all, plan, o.progress);
    const std::string collisions = collision_section(out, pile, plan, o.progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::string md = fmt::format("# verletbox: speed against error{}\n\n", o.quick ? " (quick)" : "");
    md += fmt::format("Made by `verletbox report{}` in {:.0f} s.\n\n| | |\n|---|---|\n| machine | {} |\n| OS | {} |\n"
                      "| compiler | {} |\n| flags | `{}` |\n| commit | `{}` |\n| date | {} |\n\n",
                      o.quick ? " --quick" : "", seconds, stamp.machine, stamp.os, stamp.compiler, stamp.flags,
                      stamp.commit, stamp.date);
    out.write("stamp.csv",
              fmt::format("key,value\nmachine,\"{}\"\nos,\"{}\"\ncompiler,\"{}\"\nflags,\"{}\"\ncommit,{}\n"
                          "date,{}\nquick,{}\nseconds,{:.1f}\n",
                          stamp.machine, stamp.os, stamp.compiler, stamp.flags, stamp.commit, stamp.date, int(o.quick),
                          seconds));
    md += fmt::format(
        "## Work–precision\n\nEach problem is a scene in `scenes/`, run through the same code as `verletbox run`, "
        "for every integrator that suits it, over h = 2, 1, … 2^-{} s ({} step sizes). Error is against the closed "
        "form at every step; work is force evaluations and the minimum wall time of {} repeats of the stepping alone. "
        "A row is `unstable` when the step's spectral radius ρ exceeds 1 at that hω (its error grows without bound on "
        "a long enough run) and `diverged` when the state ran away and the run stopped; both stay in the CSVs and the "
        "plots. Fitted orders use the 5 smallest h whose max error lies below 1e-1 of the motion's size and above the "
        "rounding floor (10 n^1.5 ε of it after n steps, at least 1e-10) "
        "(`orders.csv`); integrators left out are listed with the reason (`not_run.csv`).\n\n",
        static_cast<int>(-std::log2(plan.hs.back())), plan.hs.size(), plan.repeats);
    md += wp;
    md += "## Verlet start\n\nThe slides start Verlet with x₁ = x₀ + h v₀, missing (h²/2) a₀: a first-order error "
          "that the method then carries as a velocity error. The second-order start x₁ = x₀ + h v₀ + (h²/2) a₀ "
          "(the default) keeps order 2; on the projectile it is exact to rounding. From rest, the slides' start "
          "delays the pendulum by about h/2, so the period measured from the first crossing is off by about +h.\n\n";
    md += starts;
    md += "## Stability map\n\nThe spectral radius ρ of one step on d'' = -ω²d - 2ζωd', read off the real `step()` "
          "(the map of each method's memory, stepped from unit states) next to the one derived by hand from each "
          "formula; a step is stable while ρ ≤ 1 + 1e-9. The last column finds the limit a second way, from plain runs "
          "alone: the largest hω at which 20,000 steps from x = 1, v = 0.3 grow by less than 10× (resolution ρ - 1 ≈ "
          "1.3e-4, so it lands just past the limit, and finds methods with no stable step unstable only above hω ≈ "
          "0.02). Staggered (the slides' \"método intercalado\") is neutrally "
          "stable for pure oscillation only: with any damping its parasitic root has ρ > 1 at every h, so a long "
          "damped run grows as e^(+ζωt) while the truth decays (see the damped spring's energy run).\n\n";
    md += stability;
    md += fmt::format(
        "## Energy over long runs\n\n{} steps of each scene's own h, energy error against the closed "
        "form (the damped spring's truth decays; staggered's parasitic root grows until the run stops). On the "
        "projectile every method but Euler (and the slides' start) is exact in exact arithmetic, so what "
        "grows there is rounding, which scales with |x| (5e8 m after 10⁶ steps) and grows fastest in the "
        "two-step Verlet form, where each rounding of x becomes a velocity error.\n\n",
        plan.long_steps);
    md += energy;
    md += fmt::format(
        "## Collisions\n\n`pile_5k.toml` (5000 circles settling into a box) for {} frames at each substeps × "
        "passes, and Box2D 2.4.1 at each velocity-iteration count (position iterations {}, continuous collision {}). "
        "Overlaps and kinetic energy are read at the end. A row is on the Pareto front when no other row is both "
        "faster and closer (mean overlap, or kinetic energy left).\n\n",
        plan.collisions.frames, pile.box2d.position_iterations, pile.box2d.continuous ? "on" : "off");
    md += collisions;
    out.write("index.md", md);
    if (o.progress) *o.progress << fmt::format("report: {}/index.md written in {:.0f} s\n", o.out_dir, seconds);
}

} // namespace vbx
