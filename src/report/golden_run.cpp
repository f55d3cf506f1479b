#include "golden_run.h"

#include <chrono>
#include <filesystem>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include <verletbox/errors.h>
#include <verletbox/png.h>
#include <verletbox/scene_load.h>

#include "output_paths.h"
#include "simulation.h"

namespace vbx {

namespace fs = std::filesystem;

namespace {

std::string reference_of(const GoldenManifest& m, const GoldenImage& g) {
    return (fs::path(m.references) / (g.name + ".png")).string();
}

struct Job {
    const GoldenImage* image;
    Scene scene;
};

// Every scene read (and its time checked) before anything is drawn or written.
std::vector<Job> jobs_of(const GoldenManifest& m, const std::vector<std::string>& names) {
    std::set<std::string> wanted(names.begin(), names.end());
    for (const std::string& n : names) {
        bool found = false;
        for (const GoldenImage& g : m.images) found |= g.name == n;
        if (!found) throw UsageError(fmt::format("{}: no image named '{}'", m.path, n));
    }
    std::vector<Job> jobs;
    for (const GoldenImage& g : m.images) {
        if (!wanted.empty() && !wanted.count(g.name)) continue;
        Scene s = load_scene_file(g.scene);
        if (s.pendulum == std::nullopt && s.particles.empty())
            throw UsageError(fmt::format("{}:{}: image '{}': the scene has nothing to draw", m.path, g.line, g.name));
        RenderDef r = s.render.value_or(RenderDef{});
        if (g.width > 0) r.width = g.width, r.height = g.height;
        s.render = r;
        steps_for_time(s, g.time, fmt::format("{}:{}: image '{}' time", m.path, g.line, g.name), false);
        jobs.push_back({&g, std::move(s)});
    }
    return jobs;
}

Rgba8Image draw(const Job& j, const GoldenOptions& o) {
    const RenderDef r = *j.scene.render;
    return {r.width, r.height, render_at(j.scene, j.image->time, o.threads, false, o.gl)};
}

std::string xml(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string verdict(const GoldenOutcome& r) {
    if (r.missing) return "no reference (verletbox golden update)";
    return fmt::format("{} mismatched pixel(s), {} allowed", r.diff.mismatched, r.allowed);
}

} // namespace

std::vector<GoldenOutcome> golden_check(const GoldenManifest& m, const GoldenOptions& o) {
    const std::vector<Job> jobs = jobs_of(m, {});
    const std::string out = o.out.empty() ? m.out : o.out;
    OutputPaths paths;
    paths.input(m.path, "manifest");
    for (const Job& j : jobs) {
        paths.input(j.image->scene, "scene");
        paths.file((fs::path(out) / (j.image->name + ".actual.png")).string(), "actual image");
        paths.file((fs::path(out) / (j.image->name + ".diff.png")).string(), "diff image");
    }
    paths.check();
    std::vector<GoldenOutcome> outcomes;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        const Job& j = jobs[k];
        const GoldenImage& g = *j.image;
        if (o.progress) *o.progress << fmt::format("golden: {}/{} {}\n", k + 1, jobs.size(), g.name) << std::flush;
        const auto start = std::chrono::steady_clock::now();
        GoldenOutcome r;
        r.name = g.name;
        r.allowed = g.max_mismatched;
        const Rgba8Image actual = draw(j, o);
        const std::string ref = reference_of(m, g);
        Rgba8Image diff;
        if (!fs::exists(ref)) {
            r.missing = true;
        } else {
            const Rgba8Image expected = read_png(ref);
            if (expected.width != actual.width || expected.height != actual.height)
                throw UsageError(fmt::format("{}: {}x{}, the manifest asks for {}x{} (verletbox golden update)", ref,
                                             expected.width, expected.height, actual.width, actual.height));
            DiffOptions d;
            d.threshold = g.threshold;
            d.include_aa = g.include_aa;
            r.diff = diff_images(expected, actual, d, &diff);
            r.passed = r.diff.mismatched <= g.max_mismatched;
        }
        // A passing image leaves nothing behind, not even the files of an earlier failure.
        r.actual = (fs::path(out) / (g.name + ".actual.png")).string();
        r.diff_image = (fs::path(out) / (g.name + ".diff.png")).string();
        std::error_code ec;
        fs::remove(r.actual, ec);
        fs::remove(r.diff_image, ec);
        if (!r.passed) {
            fs::create_directories(out);
            write_png(actual, r.actual);
            if (!r.missing)
                write_png(diff, r.diff_image);
            else
                r.diff_image.clear();
        } else {
            r.actual.clear();
            r.diff_image.clear();
        }
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        outcomes.push_back(std::move(r));
    }
    return outcomes;
}

std::string golden_table(const std::vector<GoldenOutcome>& outcomes) {
    std::size_t width = 5, failed = 0;
    for (const GoldenOutcome& r : outcomes) width = std::max(width, r.name.size());
    std::string s = fmt::format("{:<{}}  result  detail\n", "image", width);
    for (const GoldenOutcome& r : outcomes) {
        failed += !r.passed;
        s += fmt::format("{:<{}}  {}  {}", r.name, width, r.passed ? "pass  " : "FAIL  ", verdict(r));
        if (!r.missing) s += fmt::format(", max channel delta {}", r.diff.max_channel_delta);
        if (!r.actual.empty()) s += fmt::format("\n{:<{}}          actual {}", "", width, r.actual);
        if (!r.diff_image.empty()) s += fmt::format("\n{:<{}}          diff   {}", "", width, r.diff_image);
        s += "\n";
    }
    return s + fmt::format("{} passed, {} failed\n", outcomes.size() - failed, failed);
}

std::string golden_junit(const GoldenManifest& m, const std::vector<GoldenOutcome>& outcomes) {
    std::size_t failed = 0;
    double total = 0.0;
    for (const GoldenOutcome& r : outcomes) failed += !r.passed, total += r.seconds;
    std::string s = fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                "<testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" time=\"{:.3f}\">\n",
                                xml("verletbox golden " + m.path), outcomes.size(), failed, total);
    for (const GoldenOutcome& r : outcomes) {
        s += fmt::format("  <testcase classname=\"golden\" name=\"{}\" time=\"{:.3f}\"", xml(r.name), r.seconds);
        if (r.passed) {
            s += "/>\n";
            continue;
        }
        s += fmt::format(">\n    <failure message=\"{}\">actual: {}\ndiff: {}</failure>\n  </testcase>\n",
                         xml(verdict(r)), xml(r.actual), xml(r.diff_image.empty() ? "-" : r.diff_image));
    }
    return s + "</testsuite>\n";
}

std::vector<std::string> golden_update(const GoldenManifest& m, const std::vector<std::string>& names,
                                       const GoldenOptions& o) {
    const std::vector<Job> jobs = jobs_of(m, names);
    OutputPaths paths;
    paths.input(m.path, "manifest");
    for (const Job& j : jobs) paths.input(j.image->scene, "scene");
    for (const Job& j : jobs) paths.file(reference_of(m, *j.image), "reference");
    paths.prepare();
    std::vector<std::string> lines;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        const Job& j = jobs[k];
        if (o.progress)
            *o.progress << fmt::format("golden: {}/{} {}\n", k + 1, jobs.size(), j.image->name) << std::flush;
        const Rgba8Image actual = draw(j, o);
        const std::string ref = reference_of(m, *j.image);
        std::string what = "new";
        if (fs::exists(ref)) {
            const Rgba8Image old = read_png(ref);
            if (old.width == actual.width && old.height == actual.height && old.rgba == actual.rgba) {
                lines.push_back(fmt::format("{}: unchanged ({})", j.image->name, ref));
                continue;
            }
            if (old.width != actual.width || old.height != actual.height) {
                what = fmt::format("resized from {}x{}", old.width, old.height);
            } else {
                DiffOptions d;
                d.threshold = j.image->threshold;
                d.include_aa = j.image->include_aa;
                const DiffResult r = diff_images(old, actual, d);
                std::int64_t bytes = 0;
                for (std::size_t i = 0; i < old.rgba.size(); ++i) bytes += old.rgba[i] != actual.rgba[i];
                what = fmt::format("changed: {} mismatched pixel(s) at threshold {:g}, {} byte(s) differ", r.mismatched,
                                   j.image->threshold, bytes);
            }
        }
        write_png(actual, ref);
        lines.push_back(fmt::format("{}: {} -> {} ({}x{})", j.image->name, what, ref, actual.width, actual.height));
    }
    return lines;
}

} // namespace vbx
