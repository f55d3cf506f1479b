// `verletbox report`: reads every scene first, then runs the sections of one table in order
// (report_sections.h, one file each) and writes index.md from their parts.
#include "report.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include <verletbox/scene_load.h>

#include <verletbox/errors.h>

#include "box2d_reference.h"
#include "report_sections.h"

namespace vbx {

namespace report {

Plan plan_for(bool quick) {
    Plan p;
    // h = 2 … 2^-finest: fine enough that Euler's O(h) error gets into its asymptotic range.
    const int finest = quick ? 13 : 14;
    for (int k = -1; k <= finest; ++k) p.hs.push_back(std::ldexp(1.0, -k));
    p.repeats = quick ? 2 : 5;
    p.long_steps = quick ? 10000 : 1000000;
    if (quick)
        p.collisions = {{1, 4, 16}, {1, 4}, {4, 16}, 60, 1};
    else
        // 1800 frames (30 s): pile_5k has settled, so the last second's kinetic energy is a
        // property of the settings, not of an avalanche in progress.
        p.collisions = {{1, 2, 4, 8, 16}, {1, 2, 4, 8}, {4, 6, 8, 12, 16}, 1800, 1};
    return p;
}

} // namespace report

namespace {
using report::Plan;
using report::ProblemResults;

// The sections, in the order of index.md.
// clang-format off
constexpr report::Section kSections[] = {
    {"work-precision",        &report::work_precision_section},
    {"verlet start",          &report::verlet_start_section},
    {"stability map",         &report::stability_section},
    {"energy over long runs", &report::energy_section},
    {"collisions",            &report::collision_section},
};
// clang-format on
} // namespace

void write_report(const ReportOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    // Every scene is read before anything is written: a bad one leaves no folder behind.
    std::vector<ProblemResults> all;
    const bool only_collisions = !o.collisions_scene.empty();
    for (const char* name : report::kReferenceScenes) {
        if (only_collisions) break;
        ProblemResults pr{reference_problem(load_scene_file(o.scenes_dir + "/" + name + ".toml")), {}, {}, {}};
        pr.suit = suitable_integrators(pr.problem);
        all.push_back(std::move(pr));
    }
    const Scene pile = load_scene_file(only_collisions ? o.collisions_scene : o.scenes_dir + "/pile_5k.toml");
    if (const std::string why = box2d_unsupported(pile); !why.empty())
        throw UsageError(pile.source + ": the collision sweep runs Box2D: " + why);
    if (!pile.collisions) throw UsageError(pile.source + ": the collision sweep needs a scene with [collisions]");
    const ReportFolder out(o.out_dir);
    const Plan plan = report::plan_for(o.quick);
    const BuildStamp stamp = build_stamp();
    report::Context context{out, all, pile, plan, o.progress};
    std::vector<std::string> parts;
    for (const report::Section& section : kSections)
        if (!only_collisions || section.write == &report::collision_section) parts.push_back(section.write(context));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::string md = fmt::format("# verletbox: speed against error{}\n\n", o.quick ? " (quick)" : "");
    md += fmt::format("Made by `verletbox report{}` in {:.0f} s.\n\n| | |\n|---|---|\n| machine | {} |\n| OS | {} |\n"
                      "| compiler | {} |\n| flags | `{}` |\n| commit | `{}` |\n| date | {} |\n\n",
                      o.quick ? " --quick" : "", seconds, stamp.machine, stamp.os, stamp.compiler, stamp.flags,
                      stamp.commit, stamp.date);
    out.write("stamp.csv",
              fmt::format("key,value\nmachine,\"{}\"\nos,\"{}\"\ncompiler,\"{}\"\nflags,\"{}\"\ncommit,{}\n"
                          "date,{}\nquick,{}\nseconds,{:.1f}\n",
                          stamp.machine, stamp.os, stamp.compiler, stamp.flags, stamp.commit, stamp.date, int(o.quick),
                          seconds));
    for (const std::string& part : parts) md += part;
    out.write("index.md", md);
    if (o.progress) *o.progress << fmt::format("report: {}/index.md written in {:.0f} s\n", o.out_dir, seconds);
}

} // namespace vbx
