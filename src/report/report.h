#pragma once
// `verletbox report`: speed against error (docs/performance.md "Speed against error") as a folder of CSVs, gnuplot
// plots and an index.md that embeds them.
#include <iosfwd>
#include <string>

namespace vbx {

struct ReportOptions {
    std::string out_dir = "report";
    std::string scenes_dir = "scenes"; // where projectile.toml, spring.toml, … and pile_5k.toml are
    bool quick = false;                // fewer steps, frames and repeats: for CI, under a minute
    std::string collisions_scene;      // set: only the collision sweep, on this scene (a user's)
    std::ostream* progress = nullptr;  // one line per section, or nothing
};

/// Measure everything and write out_dir/index.md, its CSVs, plots/*.gp and plots/*.png.
/// Every file is written whole (temporary name, then rename). Throws std::runtime_error when
/// gnuplot is missing or a scene is not what the report expects.
void write_report(const ReportOptions& options);

/// Machine, compiler, flags and commit, as "key: value" lines.
struct BuildStamp {
    std::string machine, os, compiler, flags, commit, date;
};
BuildStamp build_stamp();

} // namespace vbx
