// Report section: work–precision of every integrator on each reference problem, and the fitted orders.
#include <algorithm>
#include <cmath>
#include <set>

#include "report_sections.h"

namespace vbx::report {

namespace {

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

std::string problem_section(const ReportFolder& out, ProblemResults& pr, const Plan& plan, std::ostream* progress) {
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

    // One panel per integrator (the others in grey behind it): methods with equal errors, such
    // as the Verlet family on a spring, would otherwise hide each other.
    std::vector<Series> by_h, by_time;
    for (const IntegratorChoice& c : pr.suit.run) {
        by_h.push_back({csv, 2, c.label, "$3 : NaN):8", "linespoints", fit_label(c, pr.fits[c.label])});
        by_time.push_back({csv, 2, c.label, "$11 : NaN):8", "linespoints", c.label});
    }
    // Each panel marks its own integrator's unstable and diverged rows.
    std::vector<std::vector<std::string>> markers;
    for (const IntegratorChoice& c : pr.suit.run) {
        auto marker = [&](const char* status, const char* y, const char* style) {
            return fmt::format("{} every ::1 using (strcol(2) eq {} && strcol(6) eq \"{}\" ? $3 : NaN):{} with {} "
                               "notitle",
                               gp_string(csv), gp_string(c.label), status, y, style);
        };
        markers.push_back({marker("unstable", "8", "points pt 6 ps 1.5 lc rgb 'black'"),
                           marker("diverged", "(1e3)", "points pt 2 ps 1.5 lc rgb 'red'")});
    }
    const std::string common = "set logscale xy\nset format x \"1e%T\"\nset format y \"1e%T\"\nunset key\nset grid\n";
    const std::string h_png = out.plot_panels(
        "wp_h_" + p.name, common + fmt::format("set xlabel \"h (s)\"\nset ylabel \"max error ({})\"\n", unit_of(p)),
        p.name + ": max error over the run against h, one panel per integrator (the others in grey); "
                 "black circles: unstable (ρ > 1), red crosses: diverged (drawn at 1e3)",
        highlight_panels(by_h, markers));
    const std::string t_png = out.plot_panels(
        "wp_time_" + p.name,
        common + fmt::format("set xlabel \"wall time (s, min of {} repeats)\"\nset ylabel \"max error ({})\"\n",
                             plan.repeats, unit_of(p)),
        p.name + ": work-precision, one panel per integrator (the others in grey)", highlight_panels(by_time));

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

} // namespace

std::string work_precision_section(Context& ctx) {
    const ReportFolder& out = ctx.out;
    const Plan& plan = ctx.plan;
    std::vector<ProblemResults>& all = ctx.problems;
    std::string md = fmt::format(
        "## Work–precision\n\nEach problem is a scene in `scenes/`, run through the same code as `verletbox run`, "
        "for every integrator that suits it, over h = 2, 1, … 2^-{} s ({} step sizes). Error is against the closed "
        "form at every step; work is force evaluations and the minimum wall time of {} repeats of the stepping alone. "
        "A row is `unstable` when the step's spectral radius ρ exceeds 1 at that hω (its error grows without bound on "
        "a long enough run) and `diverged` when the state ran away and the run stopped; both stay in the CSVs and the "
        "plots. Fitted orders use the 5 smallest h whose max error lies below 1e-1 of the motion's size and above the "
        "rounding floor (10 n^1.5 ε of it after n steps, at least 1e-10) "
        "(`orders.csv`); integrators left out are listed with the reason (`not_run.csv`).\n\n",
        static_cast<int>(-std::log2(plan.hs.back())), plan.hs.size(), plan.repeats);
    for (ProblemResults& pr : all) md += problem_section(out, pr, plan, ctx.progress);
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

    return md;
}

} // namespace vbx::report
