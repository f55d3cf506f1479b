// Report section: the stability map, ρ of each method's one-step map and the limits it gives.
#include <algorithm>
#include <cmath>
#include <set>

#include "report_sections.h"

namespace vbx::report {

namespace {

std::string body(const ReportFolder& out, const std::vector<ProblemResults>& all) {
    std::string csv = "problem,zeta,integrator,measured_h_omega,theory_h_omega,relative_difference,stable_again_from,"
                      "plain_run_h_omega\n";
    std::string curve = "problem,zeta,integrator,h_omega,rho_measured,rho_theory\n";
    std::string md = "| problem | ζ | integrator | largest stable hω, measured | theory | difference | stable again "
                     "from hω (up to 6) | plain runs |\n|---|---|---|---|---|---|---|---|\n";
    std::vector<std::pair<std::string, std::string>> plots; // (name, script), drawn once the CSVs exist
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
        plots.emplace_back(
            p.name, fmt::format("set yrange [0.4:1.6]\nset xrange [0:4]\nset key outside right top\nset grid\n"
                                "set title {}\nset xlabel \"h ω\"\nset ylabel \"spectral radius ρ of one step\"\n",
                                gp_string(fmt::format("{} (ζ = {}): stable where ρ ≤ 1", p.name, p.zeta))) +
                        join_plot(clauses));
    }
    out.write("stability.csv", csv);
    out.write("stability_curve.csv", curve);
    // gnuplot reads stability_curve.csv: drawn only now that it is written (drawn before, a
    // fresh folder had blank plots and a re-run showed the previous run's data).
    std::string images;
    for (const auto& [name, script] : plots)
        images += fmt::format("![spectral radius, {}]({})\n", name, out.plot("stability_" + name, script));
    return md +
           "\nCSV: [`stability.csv`](stability.csv), [`stability_curve.csv`](stability_curve.csv) (ρ against hω, "
           "measured and theory).\n\n" +
           images + "\n";
}

} // namespace

std::string stability_section(Context& ctx) {
    const ReportFolder& out = ctx.out;
    [[maybe_unused]] const Plan& plan = ctx.plan;
    std::string md =
        "## Stability map\n\nThe spectral radius ρ of one step on d'' = -ω²d - 2ζωd', read off the real `step()` "
        "(the map of each method's memory, stepped from unit states) next to the one derived by hand from each "
        "formula; a step is stable while ρ ≤ 1 + 1e-9. The last column finds the limit a second way, from plain runs "
        "alone: the largest hω at which 20,000 steps from x = 1, v = 0.3 grow by less than 10× (resolution ρ - 1 ≈ "
        "1.3e-4, so it lands just past the limit, and finds methods with no stable step unstable only above hω ≈ "
        "0.02). Staggered (the slides' \"método intercalado\") is neutrally "
        "stable for pure oscillation only: with any damping its parasitic root has ρ > 1 at every h, so a long "
        "damped run grows as e^(+ζωt) while the truth decays (see the damped spring's energy run).\n\n";
    return md + body(out, ctx.problems);
}

} // namespace vbx::report
