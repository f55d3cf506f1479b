// Report section: energy over long runs against the closed forms.
#include <algorithm>
#include <cmath>
#include <set>

#include "report_sections.h"

namespace vbx::report {

namespace {

std::string body(const ReportFolder& out, const std::vector<ProblemResults>& all, const Plan& plan,
                 std::ostream* progress) {
    std::string md = fmt::format("| problem | h (s) | integrator | status | steps run | energy error at the end | "
                                 "max energy error |\n|---|---|---|---|---|---|---|\n");
    std::string summary = "problem,integrator,h,steps_asked,steps_done,status,final_energy_error,max_energy_error\n";
    std::string plots;
    for (const ProblemResults& pr : all) {
        const ReferenceProblem& p = pr.problem;
        std::string csv = "problem,integrator,h,step,t,energy_error,status\n";
        std::vector<Series> clauses;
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
            clauses.push_back({file, 2, c.label, "$5 : NaN):6", "lines", c.label});
        }
        out.write(file, csv);
        // One panel per integrator, the others in grey: equal energy errors hide each other.
        const std::string png = out.plot_panels(
            "energy_" + p.name,
            "set logscale xy\nset format x \"1e%T\"\nset format y \"1e%T\"\nunset key\nset grid\n"
            "set xlabel \"t (s)\"\nset ylabel \"|E - E_exact| / E_0\"\n",
            fmt::format("{}: energy error over {} steps of h = {} s (max since the previous sample), one panel per "
                        "integrator (the others in grey)",
                        p.name, plan.long_steps, p.scene.h),
            highlight_panels(clauses));
        plots += fmt::format("![energy error, {}]({})\n", p.name, png);
        if (progress) *progress << "report: energy run " << p.name << "\n";
    }
    out.write("energy_runs.csv", summary);
    return md + "\nCSV: [`energy_runs.csv`](energy_runs.csv) (one row per run), `energy_<problem>.csv` (samples).\n\n" +
           plots + "\n";
}

} // namespace

std::string energy_section(Context& ctx) {
    const ReportFolder& out = ctx.out;
    [[maybe_unused]] const Plan& plan = ctx.plan;
    std::string md = fmt::format(
        "## Energy over long runs\n\n{} steps of each scene's own h, energy error against the closed "
        "form (the damped spring's truth decays; staggered's parasitic root grows until the run stops). On the "
        "projectile every method but Euler (and the slides' start) is exact in exact arithmetic, so what "
        "grows there is rounding, which scales with |x| (5e8 m after 10⁶ steps) and grows fastest in the "
        "two-step Verlet form, where each rounding of x becomes a velocity error.\n\n",
        plan.long_steps);
    return md + body(out, ctx.problems, plan, ctx.progress);
}

} // namespace vbx::report
