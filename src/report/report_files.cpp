#include "report_files.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "atomic_file.h"
#include "process.h"

namespace vbx {

namespace fs = std::filesystem;

ReportFolder::ReportFolder(std::string dir) : dir_(std::move(dir)) {
    if (run_program({"gnuplot", "--version"}).exit_code != 0)
        throw std::runtime_error("report: gnuplot is not on PATH (Debian: apt-get install gnuplot-nox)");
    fs::create_directories(fs::path(dir_) / "plots");
}

void ReportFolder::write(const std::string& name, const std::string& content) const {
    AtomicFile f((fs::path(dir_) / name).string());
    f.stream() << content;
    f.commit();
}

// The report's series colours (a ten-colour qualitative palette with no grey, which the plots'
// grids and reference lines use), each with a dash pattern.
constexpr const char* kPalette = "set linetype 1 lc rgb '#1f77b4' dt 1 lw 2\n"
                                 "set linetype 2 lc rgb '#ff7f0e' dt 2 lw 2\n"
                                 "set linetype 3 lc rgb '#2ca02c' dt 3 lw 2\n"
                                 "set linetype 4 lc rgb '#d62728' dt 4 lw 2\n"
                                 "set linetype 5 lc rgb '#9467bd' dt 5 lw 2\n"
                                 "set linetype 6 lc rgb '#8c564b' dt 1 lw 2\n"
                                 "set linetype 7 lc rgb '#e377c2' dt 2 lw 2\n"
                                 "set linetype 8 lc rgb '#bcbd22' dt 3 lw 2\n"
                                 "set linetype 9 lc rgb '#17becf' dt 4 lw 2\n"
                                 "set linetype 10 lc rgb '#000080' dt 5 lw 2\n"
                                 "set linetype cycle 10\n";

std::string ReportFolder::plot(const std::string& name, const std::string& script) const {
    return plot_panels(name, {}, "", {script});
}

// Columns × rows of a multiplot of n panels: as square as it goes, wider than tall.
static std::pair<int, int> panel_layout(std::size_t n) {
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    return {cols, static_cast<int>((n + cols - 1) / cols)};
}

std::string ReportFolder::plot_panels(const std::string& name, const std::string& common, const std::string& title,
                                      const std::vector<std::string>& panels) const {
    const std::string png = "plots/" + name + ".png", temp = png + ".part";
    const bool multi = panels.size() > 1;
    // Not a structured binding: a lambda cannot capture one before clang 16 (Debian 12 has 14).
    const std::pair<int, int> layout = panel_layout(panels.size());
    const int cols = layout.first, rows = layout.second;
    auto script_for = [&](const std::string& output) {
        // Ten series colours, each with its own dash pattern where colours repeat, so that
        // series on top of each other stay apart. After each plot (each panel of a multiplot),
        // its plot area in pixels (x from the left, y from the bottom) goes to a line of
        // NAME.area.txt: the tests look inside it.
        std::string s = fmt::format("set terminal pngcairo noenhanced size {},{} font \",{}\"\nset output {}\n"
                                    "set datafile separator \",\"\n{}set print {}\n{}",
                                    multi ? 420 * cols : 1000, multi ? 320 * rows + 40 : 600, multi ? 10 : 11,
                                    gp_string(output), kPalette, gp_string("plots/" + name + ".area.txt"), common);
        if (multi) s += fmt::format("set multiplot layout {},{} rowsfirst title {}\n", rows, cols, gp_string(title));
        for (const std::string& panel : panels)
            s += panel + "\nprint sprintf(\"%.1f %.1f %.1f %.1f\", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, "
                         "GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)\n";
        if (multi) s += "unset multiplot\n";
        return s + "unset print\nunset output\n";
    };
    write("plots/" + name + ".gp", "# Run from the report folder: gnuplot plots/" + name + ".gp\n" + script_for(png));
    // gnuplot writes straight to its output, so it draws a copy of the script aimed at a
    // temporary name; the PNG is renamed into place only when gnuplot succeeded.
    write("plots/." + name + ".draw.gp", script_for(temp));
    const fs::path base(dir_);
    const int rc =
        run_program({"gnuplot", "plots/." + name + ".draw.gp"}, dir_, (base / ("plots/." + name + ".err")).string())
            .exit_code;
    fs::remove(base / ("plots/." + name + ".draw.gp"));
    if (rc != 0) {
        fs::remove(base / temp);
        throw std::runtime_error(
            fmt::format("report: gnuplot failed on plots/{}.gp (see {}/plots/.{}.err)", name, dir_, name));
    }
    fs::remove(base / ("plots/." + name + ".err"));
    fs::rename(base / temp, base / png);
    return png;
}

std::string csv_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{}", v);
}

std::string md_number(double v) {
    if (std::isnan(v)) return "—";
    if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
    return fmt::format("{:.3g}", v);
}

std::string gp_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

} // namespace vbx
