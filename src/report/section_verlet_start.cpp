// Report section: the slides' Verlet start against the second-order one.
#include <algorithm>
#include <cmath>
#include <set>

#include "report_sections.h"

namespace vbx::report {

namespace {

std::string body(const ReportFolder& out, const std::vector<ProblemResults>& all) {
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

} // namespace

std::string verlet_start_section(Context& ctx) {
    const ReportFolder& out = ctx.out;
    [[maybe_unused]] const Plan& plan = ctx.plan;
    std::string md =
        "## Verlet start\n\nThe slides start Verlet with x₁ = x₀ + h v₀, missing (h²/2) a₀: a first-order error "
        "that the method then carries as a velocity error. The second-order start x₁ = x₀ + h v₀ + (h²/2) a₀ "
        "(the default) keeps order 2; on the projectile it is exact to rounding. From rest, the slides' start "
        "delays the pendulum by about h/2, so the period measured from the first crossing is off by about +h.\n\n";
    return md + body(out, ctx.problems);
}

} // namespace vbx::report
