#pragma once
// The report's folder: CSV and Markdown files written whole, and gnuplot plots rendered from
// scripts kept beside them (so anyone can re-run `gnuplot plots/NAME.gp` from the folder).
#include <string>
#include <vector>

namespace vbx {

class ReportFolder {
public:
    /// Creates dir and dir/plots; throws std::runtime_error when gnuplot is not on PATH.
    explicit ReportFolder(std::string dir);

    const std::string& dir() const { return dir_; }
    /// dir/name, written under a temporary name and renamed.
    void write(const std::string& name, const std::string& content) const;
    /// plots/name.gp from `script` (without terminal and output lines, which this adds), run in
    /// dir; plots/name.png appears only once gnuplot succeeded. Returns "plots/name.png".
    std::string plot(const std::string& name, const std::string& script) const;
    /// The same as a multiplot: `common` (settings shared by every panel), then one panel per
    /// script (each sets its own title and ends in a `plot`), under `title`, in a grid as
    /// square as it goes. NAME.area.txt holds one line per panel.
    std::string plot_panels(const std::string& name, const std::string& common, const std::string& title,
                            const std::vector<std::string>& panels) const;

private:
    std::string dir_;
};

/// A number for a CSV cell: shortest round-trip form; "inf", "-inf", "nan" as such.
std::string csv_number(double v);
/// A number for a Markdown table: 3 significant digits, "∞" / "—" for inf / NaN.
std::string md_number(double v);

/// gnuplot's string literal of s (double quotes, escaped).
std::string gp_string(const std::string& s);

} // namespace vbx
