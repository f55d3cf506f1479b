// `verletbox report --quick`, made once for the test run, read back from its CSVs: fitted orders
// against theory, stability limits against theory, and no run missing or hidden.
#include <array>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <verletbox/scene_load.h>

#include "png_io.h"
#include "reference_problems.h"
#include "report.h"
#include "stability.h"
#include "test_support.h"

namespace vbx {
namespace {

namespace fs = std::filesystem;

/// A CSV file as rows of named cells (quoted cells may hold commas).
struct Csv {
    std::vector<std::map<std::string, std::string>> rows;
    double num(std::size_t i, const std::string& col) const { return std::stod(rows[i].at(col)); }
};

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            cells.emplace_back();
        else
            cells.back() += c;
    }
    return cells;
}

Csv read_csv(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in) << p;
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = split(line);
    Csv csv;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = split(line);
        EXPECT_EQ(cells.size(), header.size()) << p << ": " << line;
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
        csv.rows.push_back(row);
    }
    return csv;
}

const char* kProblems[] = {"projectile", "spring", "damped_spring", "pendulum_10", "pendulum_170"};

class Report : public ::testing::Test {
protected:
    // CTest makes the report once (the `report_quick` fixture runs the binary); a test binary
    // run on its own makes it here if that folder has none.
    static void SetUpTestSuite() {
        dir_ = VERLETBOX_REPORT_QUICK_DIR;
        if (fs::exists(dir_ / "index.md")) return;
        ReportOptions o;
        o.out_dir = dir_.string();
        o.scenes_dir = VERLETBOX_SCENES_DIR;
        o.quick = true;
        write_report(o);
    }
    static Csv csv(const std::string& name) { return read_csv(dir_ / name); }
    static ReferenceProblem problem(const std::string& name) {
        return reference_problem(load_scene_file(test::scene_path(name + ".toml")));
    }
    static inline fs::path dir_;
};

// Every fitted order within ±0.1 of theory. Where there is no fit, the reason must be the
// expected one: second-order methods on the projectile (a quadratic) are exact to rounding;
// Euler on the 170° pendulum gains energy until it goes over the top before its error is small.
// One fit is known to miss: RK4 on the 170° pendulum is pre-asymptotic down to the rounding floor
// (error ratios per halving 32, 34, 36, 44, 121 and, in long double, 7, 9, 13 after that:
// the h⁴ and h⁵ terms cancel near h = 2e-3), so it is checked to be above 4, not at 4.
TEST_F(Report, FittedOrdersMatchTheory) {
    const Csv orders = csv("orders.csv");
    int fitted = 0;
    for (std::size_t i = 0; i < orders.rows.size(); ++i) {
        const auto& r = orders.rows[i];
        const std::string what = r.at("problem") + " " + r.at("integrator");
        const double expected = orders.num(i, "expected_order");
        if (r.at("fitted_order") == "nan") {
            const bool exact = r.at("problem") == "projectile" && expected >= 2.0;
            const bool over_the_top = r.at("problem") == "pendulum_170" && r.at("integrator") == "euler";
            EXPECT_TRUE(exact || over_the_top) << what << ": " << r.at("note");
            if (exact) {
                EXPECT_NE(r.at("note").find("exact to rounding"), std::string::npos) << what;
            }
            continue;
        }
        ++fitted;
        const double p = orders.num(i, "fitted_order");
        if (what == "pendulum_170 rk4") {
            EXPECT_GT(p, 4.1) << "the known pre-asymptotic fit now matches: update this test and the README";
            continue;
        }
        EXPECT_NEAR(p, expected, 0.1) << what;
        EXPECT_GE(orders.num(i, "points"), 3) << what;
    }
    EXPECT_GE(fitted, 28); // 36 rows: 5 exact, 1 without a fit
}

// Measured stability limits within 2% of theory; "none" (theory 0) found unstable down to 1e-4.
// The same for the limits found by plain runs.
TEST_F(Report, StabilityLimitsWithinTwoPercentOfTheory) {
    const Csv s = csv("stability.csv");
    ASSERT_EQ(s.rows.size(), 13u); // 6 methods on the harmonic spring, 7 on the damped one
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        const double theory = s.num(i, "theory_h_omega"), measured = s.num(i, "measured_h_omega");
        const std::string what = s.rows[i].at("problem") + " " + s.rows[i].at("integrator");
        // The plain-run column: within 2% too, or under 0.02 (its resolution) where theory is 0.
        const double by_runs = s.num(i, "plain_run_h_omega");
        if (theory == 0.0) {
            EXPECT_LT(measured, 1e-4) << what;
            EXPECT_LT(by_runs, 0.02) << what;
        } else {
            EXPECT_NEAR(measured, theory, 0.02 * theory) << what;
            EXPECT_NEAR(by_runs, theory, 0.02 * theory) << what;
        }
    }
}

// Every suitable integrator has a row at every h of the sweep (2, 1, … 2^-13), and every
// integrator not run is in not_run.csv with a reason: nothing is dropped.
TEST_F(Report, NoRowMissing) {
    const Csv not_run = csv("not_run.csv");
    for (const char* name : kProblems) {
        const ReferenceProblem p = problem(name);
        const Suitability suit = suitable_integrators(p);
        const Csv wp = csv(std::string("wp_") + name + ".csv");
        std::map<std::string, std::set<double>> hs;
        for (std::size_t i = 0; i < wp.rows.size(); ++i) hs[wp.rows[i].at("integrator")].insert(wp.num(i, "h"));
        EXPECT_EQ(hs.size(), suit.run.size()) << name;
        for (const IntegratorChoice& c : suit.run) {
            ASSERT_EQ(hs[c.label].size(), 15u) << name << " " << c.label;
            EXPECT_EQ(*hs[c.label].rbegin(), 2.0);
            EXPECT_EQ(*hs[c.label].begin(), std::ldexp(1.0, -13));
        }
        std::set<std::string> methods;
        for (const IntegratorChoice& c : suit.run) methods.insert(std::string(method_name(c.method)));
        for (const auto& r : not_run.rows)
            if (r.at("problem") == name) {
                EXPECT_FALSE(r.at("reason").empty());
                methods.insert(r.at("integrator"));
            }
        EXPECT_EQ(methods.size(), all_methods().size()) << name << ": every method is run or said why not";
    }
}

// Rows past the stability limit are kept and marked: status is `unstable` exactly where the
// hand-derived map of the method has ρ > 1 at the row's hω (or `diverged`, with infinite
// errors, where the run ran away). Steps within 1e-6 of ρ = 1 (hω = 2 exactly for the Verlet
// family: a double root at -1) may fall either side.
TEST_F(Report, UnstableRowsArePresentAndMarked) {
    int unstable = 0;
    for (const char* name : {"spring", "damped_spring"}) {
        const double zeta = problem(name).zeta;
        const Csv wp = csv(std::string("wp_") + name + ".csv");
        for (std::size_t i = 0; i < wp.rows.size(); ++i) {
            const auto& r = wp.rows[i];
            const std::string label = r.at("integrator");
            const Method method = *method_from_name(label.substr(0, label.find("-slides-start")));
            const double rho = theory_spectral_radius(method, wp.num(i, "h_omega"), zeta);
            const std::string what = std::string(name) + " " + label + " h " + r.at("h");
            if (r.at("status") == "diverged") {
                EXPECT_GT(rho, 1.0) << what;
                EXPECT_EQ(r.at("max_error"), "inf") << what;
                continue;
            }
            if (std::abs(rho - 1.0) < 1e-6) continue;
            EXPECT_EQ(r.at("status"), rho > 1.0 ? "unstable" : "ok") << what;
            unstable += rho > 1.0;
        }
    }
    // Euler undamped (15 rows), staggered damped (15) and the largest steps of the others.
    EXPECT_GE(unstable, 40);
}

// The long runs against closed forms: Euler multiplies the spring's energy by (1 + h²ω²) per
// step; Verlet's energy error (with its reconstructed v) oscillates with amplitude (hω)²/4;
// staggered on the damped spring grows while the truth decays; Euler's projectile is off by
// exactly m|g|²ht/2.
TEST_F(Report, LongEnergyRunsShowWhatTheoryPredicts) {
    const Csv e = csv("energy_runs.csv");
    std::map<std::string, std::size_t> at;
    for (std::size_t i = 0; i < e.rows.size(); ++i) at[e.rows[i].at("problem") + " " + e.rows[i].at("integrator")] = i;
    for (const char* name : kProblems)
        EXPECT_EQ(suitable_integrators(problem(name)).run.size(),
                  std::count_if(e.rows.begin(), e.rows.end(), [&](auto& r) { return r.at("problem") == name; }));
    const std::size_t euler = at.at("spring euler"), verlet = at.at("spring verlet"),
                      st = at.at("damped_spring staggered");
    const double h = e.num(euler, "h"), n = e.num(euler, "steps_done"), x = 2.0 * h; // ω = 2
    // Rounding of 10⁴ products: relative 1e-12 of (1 + x²)ⁿ.
    EXPECT_NEAR(e.num(euler, "final_energy_error"), std::pow(1.0 + x * x, n) - 1.0, 1e-9 * std::pow(1.0 + x * x, n));
    // The amplitude (hω)²/4 is reached within 1% over the run's many periods.
    EXPECT_NEAR(e.num(verlet, "max_energy_error"), x * x / 4.0, 0.01 * x * x / 4.0);
    EXPECT_EQ(e.rows[st].at("status"), "unstable");
    EXPECT_GT(e.num(st, "final_energy_error"), 1.0);
    // Euler's projectile: v is exact, x lags by g h t/2, so E is off by m|g|²ht/2 exactly.
    const ReferenceProblem proj = problem("projectile");
    const std::size_t pe = at.at("projectile euler");
    const double t = e.num(pe, "steps_done") * e.num(pe, "h"), g2 = dot(proj.projectile.g, proj.projectile.g);
    const double e0 = proj.energy(proj.projectile.x0, proj.projectile.v0) / proj.mass;
    // Rounding: the methods that are exact here end 1.3e-9 off on the same run; 1e-8 over that.
    EXPECT_NEAR(e.num(pe, "final_energy_error"), g2 * e.num(pe, "h") * t / 2.0 / e0, 1e-8);
}

// docs/physics.md "Integrators": the slides' start delays a pendulum released from rest by h/2, so the period from
// the first crossing is off by +h (to 5%); the second-order start's is under h/10.
TEST_F(Report, SlidesStartShiftsThePendulumPeriodByH) {
    const Csv v = csv("verlet_start.csv");
    int checked = 0;
    for (std::size_t i = 0; i < v.rows.size(); ++i) {
        if (v.rows[i].at("problem").rfind("pendulum", 0) != 0) continue;
        for (const auto& [col, h] :
             {std::pair{"period_error_h_0.01", 0.01}, std::pair{"period_error_h_0.001", 0.001}}) {
            const double err = v.num(i, col);
            if (v.rows[i].at("start") == "slides")
                EXPECT_NEAR(err, h, 0.05 * h) << v.rows[i].at("problem");
            else
                EXPECT_LT(std::abs(err), 0.1 * h) << v.rows[i].at("problem");
            ++checked;
        }
    }
    EXPECT_EQ(checked, 8);
}

// The collision sweep has every combination, and its Pareto fronts are the non-dominated rows.
TEST_F(Report, CollisionSweepIsCompleteAndItsFrontsAreNonDominated) {
    const Csv c = csv("collisions.csv");
    // quick: substeps {1,4,16} × passes {1,4}, the three substep counts warm-started, Box2D at 4 and 16
    ASSERT_EQ(c.rows.size(), 3u * 2u + 3u + 2u);
    int warm = 0;
    for (std::size_t i = 0; i < c.rows.size(); ++i)
        if (c.rows[i].at("warm_start") == "1") {
            EXPECT_EQ(c.rows[i].at("passes"), "1");
            EXPECT_NE(c.rows[i].at("label").find("warm"), std::string::npos);
            ++warm;
        }
    EXPECT_EQ(warm, 3);
    for (const auto& [flag, col] :
         {std::pair{"pareto_overlap", "mean_overlap"}, std::pair{"pareto_energy", "kinetic_energy_last_s_mean"}}) {
        int on_front = 0;
        for (std::size_t i = 0; i < c.rows.size(); ++i) {
            bool dominated = false;
            for (std::size_t j = 0; j < c.rows.size(); ++j) {
                const double ti = c.num(i, "ms_per_frame"), tj = c.num(j, "ms_per_frame");
                const double ei = c.num(i, col), ej = c.num(j, col);
                dominated |= tj <= ti && ej <= ei && (tj < ti || ej < ei);
            }
            EXPECT_EQ(c.rows[i].at(flag) == "1", !dominated) << flag << " row " << i;
            on_front += !dominated;
        }
        EXPECT_GE(on_front, 1);
    }
}

// index.md embeds plots that exist and decode; the stamp names compiler and commit.
TEST_F(Report, IndexEmbedsRealPlotsAndIsStamped) {
    std::ifstream in(dir_ / "index.md");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string md = ss.str();
    // Every "![…](plots/NAME.png)" (std::regex is avoided: g++ 12 warns inside it under ASan).
    int images = 0;
    for (std::size_t at = md.find("](plots/"); at != std::string::npos; at = md.find("](plots/", at + 1)) {
        const std::string png = md.substr(at + 2, md.find(')', at) - at - 2);
        std::vector<std::uint8_t> rgba;
        int width = 0, height = 0;
        std::string error;
        EXPECT_TRUE(read_png((dir_ / png).string(), rgba, width, height, error)) << png << ": " << error;
        EXPECT_GT(width, 100) << png;
        EXPECT_TRUE(fs::exists(dir_ / fs::path(png).replace_extension(".gp"))) << png;
        ++images;
    }
    EXPECT_EQ(images, 5 * 2 + 1 + 2 + 5 + 2); // work-precision, Verlet start, stability, energy, collisions
#if defined(__clang__)
    EXPECT_NE(md.find("| compiler | clang "), std::string::npos); // the compiler that built this test
#else
    EXPECT_NE(md.find("| compiler | g++ "), std::string::npos);
#endif
    EXPECT_NE(md.find("| commit | `"), std::string::npos);
    for (const auto& e : fs::directory_iterator(dir_ / "plots"))
        EXPECT_EQ(e.path().filename().string().front() == '.', false) << "left behind: " << e.path();
}

// Every plot shows its data, not just its legend: inside the plot area (the pixels gnuplot
// reports in NAME.area.txt, one line per panel; the key sits outside it), count the pixels of
// each of the report's ten series colours. A blank plot (gnuplot run before its CSV was
// written, as the stability plots once were on a fresh folder) has none. A one-panel plot of
// two or more series must show at least two: series that coincide exactly hide each other
// there, which is why the busiest plots (work-precision and energy) are split into one panel
// per integrator. Each such panel draws its series with `lt K` over the others in grey, and
// must show colour K itself: a coincident series cannot hide it.
TEST_F(Report, EveryPlotShowsItsSeriesInsideThePlotArea) {
    const std::uint8_t palette[10][3] = {{0x1f, 0x77, 0xb4}, {0xff, 0x7f, 0x0e}, {0x2c, 0xa0, 0x2c}, {0xd6, 0x27, 0x28},
                                         {0x94, 0x67, 0xbd}, {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}, {0xbc, 0xbd, 0x22},
                                         {0x17, 0xbe, 0xcf}, {0x00, 0x00, 0x80}};
    int plots = 0, split = 0;
    for (const auto& e : fs::directory_iterator(dir_ / "plots")) {
        if (e.path().extension() != ".png") continue;
        const std::string name = e.path().stem().string();
        std::vector<std::uint8_t> rgba;
        int w = 0, h = 0;
        std::string error;
        ASSERT_TRUE(read_png(e.path().string(), rgba, w, h, error)) << name << ": " << error;
        std::vector<std::array<double, 4>> areas;
        std::ifstream area(dir_ / "plots" / (name + ".area.txt"));
        for (std::array<double, 4> a{}; area >> a[0] >> a[1] >> a[2] >> a[3];) areas.push_back(a);
        // The plot commands of the script, one per panel (a command ends at a line that does not
        // end in a backslash).
        std::ifstream gp(dir_ / "plots" / (name + ".gp"));
        std::stringstream script;
        script << gp.rdbuf();
        const std::string text = script.str();
        std::vector<std::string> commands;
        for (std::size_t at = text.find("\nplot "); at != std::string::npos; at = text.find("\nplot ", at + 1)) {
            std::size_t end = at + 1;
            while ((end = text.find('\n', end)) != std::string::npos && text[end - 1] == '\\') ++end;
            commands.push_back(text.substr(at + 1, end - at - 1));
        }
        ASSERT_GE(areas.size(), 1u) << name << ": no plot area";
        ASSERT_EQ(areas.size(), commands.size()) << name << ": one plot area per plot command";
        split += commands.size() > 1;
        for (std::size_t k = 0; k < commands.size(); ++k) {
            // Not a structured binding: a lambda cannot capture one before clang 16.
            const double x0 = areas[k][0], x1 = areas[k][1], y0 = areas[k][2], y1 = areas[k][3];
            auto pixels_of = [&](const std::uint8_t* c) {
                int pixels = 0;
                for (int y = h - static_cast<int>(y1) + 2; y < h - static_cast<int>(y0) - 2; ++y)
                    for (int x = static_cast<int>(x0) + 2; x < static_cast<int>(x1) - 2; ++x) {
                        const std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(y) * w + x)];
                        pixels += std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]) < 40;
                    }
                return pixels;
            };
            // Series: the clauses that use the palette (no colour of their own); `lt K` names one.
            int series = 0, highlighted = 0;
            const std::string& plot = commands[k];
            for (std::size_t at = 0; at < plot.size();) {
                std::size_t end = plot.find(", \\\n", at);
                if (end == std::string::npos) end = plot.size();
                const std::string clause = plot.substr(at, end - at);
                const bool palette_series =
                    clause.find("lc rgb") == std::string::npos && clause.find("with labels") == std::string::npos;
                series += palette_series;
                if (const std::size_t lt = clause.find(" lt "); palette_series && lt != std::string::npos)
                    highlighted = std::stoi(clause.substr(lt + 4));
                at = end + 4;
            }
            EXPECT_GE(series, 1) << name << " panel " << k;
            if (highlighted > 0) {
                EXPECT_GE(pixels_of(palette[(highlighted - 1) % 10]), 15)
                    << name << " panel " << k << ": its series (lt " << highlighted << ") is not drawn";
                continue;
            }
            int shown = 0;
            for (const auto& c : palette) shown += pixels_of(c) >= 15;
            EXPECT_GE(shown, std::min(series, 2)) << name << ": " << series << " series, " << shown << " shown";
        }
        ++plots;
    }
    EXPECT_EQ(plots, 5 * 2 + 1 + 2 + 5 + 2);
    EXPECT_EQ(split, 5 * 2 + 5) << "work-precision and energy plots: one panel per integrator";
}

} // namespace
} // namespace vbx
