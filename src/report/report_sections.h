#pragma once
// The sections of `verletbox report`, one file each, registered in one table (report.cpp): each
// measures, writes its CSVs and plots into the folder, and returns its part of index.md.
// Adding a section: its file and its row.
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include <verletbox/scene.h>

#include "collision_sweep.h"
#include "report_files.h"
#include "stability.h"
#include "work_precision.h"

namespace vbx::report {

struct Plan {
    std::vector<double> hs;            // the geometric sweep of h, s
    int repeats = 5;                   // timed runs per row (the minimum is kept)
    std::int64_t long_steps = 1000000; // the energy runs
    int energy_samples = 300;
    CollisionSweepPlan collisions;
};

/// Plan of a full report, or of `--quick`.
Plan plan_for(bool quick);

constexpr const char* kReferenceScenes[] = {"projectile", "spring", "damped_spring", "pendulum_10", "pendulum_170"};
constexpr double kTableH = 1.0 / 128.0; // the step the tables quote errors and times at

inline const char* unit_of(const ReferenceProblem& p) { return p.scene.pendulum ? "rad" : "m"; }

/// gnuplot: one `plot` clause per series, selecting rows whose column `col` equals `value`.
inline std::string series(const std::string& file, int col, const std::string& value, const std::string& using_xy,
                          const std::string& style, const std::string& title) {
    return fmt::format("{} every ::1 using (strcol({}) eq {} ? {} with {} {}", gp_string(file), col, gp_string(value),
                       using_xy, style, title.empty() ? "notitle" : "title " + gp_string(title));
}

inline std::string join_plot(const std::vector<std::string>& clauses) {
    std::string s = "plot ";
    for (std::size_t i = 0; i < clauses.size(); ++i) s += (i ? ", \\\n     " : "") + clauses[i];
    return s + "\n";
}

/// One series of a plot: the rows of `file` whose column `col` equals `value`, drawn `using`
/// with `style`, named `title`.
struct Series {
    std::string file;
    int col;
    std::string value, using_xy, style, title;
};

/// Small multiples for plots whose series coincide (methods with equal errors hide each other
/// on one plot): one panel per series, drawn in its palette colour (linetype k + 1, solid) over
/// all the others in light grey, then `markers[k]` (clauses with colours of their own, if
/// given) on top. Each panel is titled with its series' title.
inline std::vector<std::string> highlight_panels(const std::vector<Series>& all,
                                                 const std::vector<std::vector<std::string>>& markers = {}) {
    std::vector<std::string> panels;
    for (std::size_t k = 0; k < all.size(); ++k) {
        std::vector<std::string> clauses;
        for (std::size_t o = 0; o < all.size(); ++o)
            if (o != k)
                clauses.push_back(series(all[o].file, all[o].col, all[o].value, all[o].using_xy,
                                         all[o].style + " lc rgb '#c8c8c8' dt 1 lw 1", ""));
        clauses.push_back(series(all[k].file, all[k].col, all[k].value, all[k].using_xy,
                                 fmt::format("{} lt {} dt 1 lw 2", all[k].style, k % 10 + 1), ""));
        if (k < markers.size()) clauses.insert(clauses.end(), markers[k].begin(), markers[k].end());
        panels.push_back("set title " + gp_string(all[k].title) + "\n" + join_plot(clauses));
    }
    return panels;
}

inline const WorkPrecisionRow* row_at(const std::vector<WorkPrecisionRow>& rows, const std::string& label, double h) {
    for (const auto& r : rows)
        if (r.integrator == label && r.h == h) return &r;
    return nullptr;
}

struct ProblemResults {
    ReferenceProblem problem;
    Suitability suit;
    std::vector<WorkPrecisionRow> rows;
    std::map<std::string, OrderFit> fits;
};

/// What every section is given: the folder, the reference problems (read before anything is
/// written), the collision scene, the plan, and where progress lines go.
struct Context {
    const ReportFolder& out;
    std::vector<ProblemResults>& problems;
    const Scene& pile;
    const Plan& plan;
    std::ostream* progress;
};

struct Section {
    std::string_view name;
    std::string (*write)(Context& c); // its Markdown, heading included
};

std::string work_precision_section(Context& c);
std::string verlet_start_section(Context& c);
std::string stability_section(Context& c);
std::string energy_section(Context& c);
std::string collision_section(Context& c);

} // namespace vbx::report
