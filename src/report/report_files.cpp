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

std::string ReportFolder::plot(const std::string& name, const std::string& script) const {
    const std::string png = "plots/" + name + ".png", temp = png + ".part";
    auto script_for = [&](const std::string& output) {
        return fmt::format("set terminal pngcairo noenhanced size 1000,600 font \",11\"\nset output {}\n"
                           "set datafile separator \",\"\n{}\nunset output\n",
                           gp_string(output), script);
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
