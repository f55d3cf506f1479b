// verletbox: the command line. All behaviour lives in the library; this file parses flags,
// checks every path before any work (docs/safety.md), calls the library, and maps outcomes
// to exit codes: 0 success, 1 I/O or GL failure, 2 bad scene, usage or refused path, 3 the
// run became non-finite, 130 interrupted (Ctrl-C or SIGTERM). `diff`: 0 same, 1 differ, 2 error.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <verletbox/errors.h>
#include <verletbox/golden.h>
#include <verletbox/image_diff.h>
#include <verletbox/kernels.h>
#include <verletbox/render.h>
#include <verletbox/scene_load.h>

#include "advisories.h"
#include "atomic_file.h"
#include "bench.h"
#include "box2d_reference.h"
#include "compare.h"
#include "frame_output.h"
#include "golden_run.h"
#include "output_paths.h"
#include "png_io.h"
#include "report.h"
#include "simulation.h"
#include "thread_pool.h"
#include "verletbox_commit.h"

namespace {

constexpr int kExitIo = 1;
constexpr int kExitScene = 2;
constexpr int kExitRun = 3;
constexpr int kExitInterrupted = 130;

// Ctrl-C (or SIGTERM, SIGHUP) ends any command at once, with every temporary of a file not
// yet whole removed first (remove_temporaries_for_signal), so no half-written file is left.
// During `run` the first asks the run to stop after the frame in hand instead (g_stop, the run
// then cleans up as it returns), and a second ends it as any other command ends.
std::atomic<bool> g_stop{false};
std::atomic<bool> g_stop_gently{false}; // set while `run` watches g_stop
extern "C" void on_signal(int sig) {
    if (g_stop_gently.load() && !g_stop.exchange(true)) return;
    vbx::remove_temporaries_for_signal();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

int check(const std::string& path) {
    const vbx::Scene scene = vbx::load_scene_file(path);
    fmt::print("{}: ok\n", path);
    for (const std::string& line : vbx::describe(scene)) fmt::print("  {}\n", line);
    for (const vbx::Advisory& a : vbx::advisories(scene)) fmt::print("  {}{}\n", a.warning ? "WARNING: " : "", a.text);
    return 0;
}

struct RunArgs {
    std::string scene, state_csv, summary_json, out_dir, video;
    vbx::GlBackend gl = vbx::default_gl_backend();
    std::optional<double> duration;
    unsigned threads = 0; // 0: all hardware threads
    bool quiet = false, overwrite = false;
};

// A folder of frames from an earlier run is not mixed with this one's: refused, or with
// --overwrite emptied of its frames first (after every other check has passed).
void prepare_frame_folder(const std::string& dir, bool overwrite) {
    if (dir.empty()) return;
    const std::int64_t old = vbx::FrameWriter::count_frames(dir);
    if (old == 0) return;
    if (!overwrite)
        throw vbx::UsageError(fmt::format("--out {}: the folder already holds {} frame(s) (frame_*.png); give "
                                          "--overwrite to replace them",
                                          dir, old));
    vbx::FrameWriter::remove_frames(dir);
}

// A number flag must be finite: CLI11's ranges let NaN through (every comparison with it is false).
const CLI::Validator kFinite(
    [](std::string& text) {
        char* end = nullptr;

        const double v = std::strtod(text.c_str(), &end);
        return std::isfinite(v) ? std::string() : "'" + text + "' is not a finite number";
    },
    "FINITE");

// --gl osmesa|egl: the names of the back ends this build has.
CLI::Option* add_gl_option(CLI::App* cmd, vbx::GlBackend& gl) {
    std::map<std::string, vbx::GlBackend> names;
    for (vbx::GlBackend b : {vbx::GlBackend::osmesa, vbx::GlBackend::egl})
        if (vbx::gl_backend_built(b)) names.emplace(vbx::gl_backend_name(b), b);
    return cmd->add_option("--gl", gl, "OpenGL back end for frames: osmesa (default when built) or egl")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->option_text("osmesa|egl");
}

unsigned thread_count(unsigned asked) { return asked == 0 ? vbx::ThreadPool::hardware_threads() : asked; }

// Levenshtein distance: the command a mistyped one was meant to be.
std::string closest(const std::string& typed, const std::vector<std::string>& names) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const std::string& n : names) {
        std::vector<std::size_t> row(n.size() + 1);
        for (std::size_t j = 0; j <= n.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= typed.size(); ++i) {
            std::size_t diag = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= n.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (typed[i - 1] == n[j - 1] ? 0 : 1)});
                diag = up;
            }
        }
        if (row[n.size()] < best_d) best_d = row[n.size()], best = n;
    }
    return best;
}

// The report's scenes when --scenes is not given: ./scenes if it holds them, else the ones
// beside the binary: PREFIX/share/verletbox/scenes when installed, the source tree's from a
// build folder (build/PRESET/verletbox). The error names --scenes when none is found.
std::string default_scenes_dir() {
    namespace fs = std::filesystem;
    const auto holds = [](const fs::path& d) { return fs::is_regular_file(d / "pile_5k.toml"); };
    if (holds("scenes")) return "scenes";
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        for (const fs::path& d : {exe.parent_path() / "../share/verletbox/scenes", exe.parent_path() / "../../scenes"})
            if (holds(d)) return d.lexically_normal().string();
    throw vbx::UsageError("report: no scenes folder (./scenes, or one installed beside the binary); give --scenes DIR");
}

struct GoldenArgs {
    std::string manifest, out, junit;
    std::vector<std::string> names;
    vbx::GlBackend gl = vbx::default_gl_backend();
};

// `golden check`: 0 every image within its allowance, 1 one or more differ or have no
// reference, 2 an error (the manifest, a scene, a path, an unreadable reference).
int golden(const GoldenArgs& args, bool update) {
    try {
        const vbx::GoldenManifest m = vbx::load_golden_manifest(args.manifest);
        vbx::GoldenOptions o;
        o.out = args.out;
        o.threads = vbx::ThreadPool::hardware_threads();
        o.gl = args.gl;
        if (::isatty(STDERR_FILENO)) o.progress = &std::cerr;
        if (update) {
            for (const std::string& line : vbx::golden_update(m, args.names, o)) fmt::print("{}\n", line);
            return 0;
        }
        vbx::OutputPaths paths;
        paths.input(args.manifest, "manifest");
        paths.file(args.junit, "--junit");
        paths.prepare();
        std::unique_ptr<vbx::AtomicFile> junit;
        if (!args.junit.empty()) junit = std::make_unique<vbx::AtomicFile>(args.junit);
        const std::vector<vbx::GoldenOutcome> outcomes = vbx::golden_check(m, o);
        fmt::print("{}", vbx::golden_table(outcomes));
        if (junit) {
            junit->stream() << vbx::golden_junit(m, outcomes);
            junit->commit();
        }
        for (const vbx::GoldenOutcome& r : outcomes)
            if (!r.passed) return 1;
        return 0;
    } catch (const vbx::SceneError& e) {
        fmt::print(stderr, "{}\n", e.what());
    } catch (const std::exception& e) {
        fmt::print(stderr, "verletbox golden: {}\n", e.what());
    }
    return kExitScene;
}

struct DiffArgs {
    std::string a, b, mask, diff_out;
    double threshold = 0.1;
    bool include_aa = false, json = false;
    std::int64_t max_pixels = 0;
    double max_ratio = 0.0;
    std::int64_t image_pixels = vbx::PngLimits{}.max_pixels;
};

// Exit codes of `diff`: 0 within the allowance, 1 the images differ, 2 an error (any: an
// unreadable or oversized input, sizes that differ, no memory, an unwritable --diff-out).
int diff_images(const DiffArgs& args) {
    vbx::OutputPaths paths;
    paths.input(args.a, "image");
    paths.input(args.b, "image");
    if (!args.mask.empty()) paths.input(args.mask, "mask");
    paths.file(args.diff_out, "--diff-out");
    paths.prepare();
    std::unique_ptr<vbx::AtomicFile> out_file;
    if (!args.diff_out.empty()) out_file = std::make_unique<vbx::AtomicFile>(args.diff_out);
    vbx::PngLimits limits;
    limits.max_pixels = args.image_pixels;
    auto load = [&](const std::string& path, vbx::Rgba8Image& img) {
        std::string error;
        if (!vbx::read_png(path, img.rgba, img.width, img.height, error, limits)) {
            fmt::print(stderr, "verletbox diff: cannot read {}: {}\n", path, error);
            return false;
        }
        return true;
    };
    vbx::Rgba8Image a, b, mask;
    if (!load(args.a, a) || !load(args.b, b)) return kExitScene;
    if (a.width != b.width || a.height != b.height) {
        fmt::print(stderr, "verletbox diff: sizes differ: {} is {}x{}, {} is {}x{}\n", args.a, a.width, a.height,
                   args.b, b.width, b.height);
        return kExitScene;
    }
    vbx::DiffOptions options;
    options.threshold = args.threshold;
    options.include_aa = args.include_aa;
    if (!args.mask.empty()) {
        if (!load(args.mask, mask)) return kExitScene;
        if (mask.width != a.width || mask.height != a.height) {
            fmt::print(stderr, "verletbox diff: the mask {} is {}x{}, the images are {}x{}\n", args.mask, mask.width,
                       mask.height, a.width, a.height);
            return kExitScene;
        }
        options.mask = &mask;
    }
    vbx::Rgba8Image out;
    const vbx::DiffResult r = vbx::diff_images(a, b, options, out_file ? &out : nullptr);
    if (out_file) {
        const std::vector<std::uint8_t> png = vbx::encode_png(out.rgba.data(), out.width, out.height);
        out_file->stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
        out_file->commit();
    }
    // Either allowance passes; with neither given, only identical (counted) pixels pass.
    const bool pass = r.mismatched <= args.max_pixels || r.ratio <= args.max_ratio;
    auto psnr = [&] { return std::isfinite(r.psnr) ? fmt::format("{:.2f}", r.psnr) : std::string("inf"); };
    if (args.json)
        fmt::print("{{\"mismatched\": {}, \"ratio\": {}, \"max_channel_delta\": {}, \"psnr\": {}, "
                   "\"antialiased\": {}, \"ignored\": {}, \"width\": {}, \"height\": {}}}\n",
                   r.mismatched, r.ratio, r.max_channel_delta, std::isfinite(r.psnr) ? psnr() : "null", r.antialiased,
                   r.ignored, a.width, a.height);
    else
        fmt::print(
            "mismatched {} of {} pixels ({:.4g} %), anti-aliased {}, ignored {}, max channel delta {}, PSNR {} dB\n",
            r.mismatched, static_cast<std::int64_t>(a.width) * a.height - r.ignored, 100.0 * r.ratio, r.antialiased,
            r.ignored, r.max_channel_delta, psnr());
    return pass ? 0 : 1;
}

int diff(const DiffArgs& args) {
    try {
        return diff_images(args);
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "verletbox diff: out of memory\n");
    } catch (const std::exception& e) {
        fmt::print(stderr, "verletbox diff: {}\n", e.what());
    }
    return kExitScene;
}

struct BenchArgs {
    std::string scene;
    std::int64_t frames = 60;
    std::vector<unsigned> threads; // empty: all hardware threads
    int repeat = 1;
    bool box2d = false;
    std::optional<vbx::Kernels> kernels; // default: the best this CPU runs
    std::optional<int> substeps;         // default: the scene's
    std::optional<int> passes;           // default: the scene's [collisions] passes
    std::optional<int> velocity_sweeps;  // default: the scene's [collisions] velocity_sweeps
};

int bench(const BenchArgs& args) {
    vbx::Scene scene = vbx::load_scene_file(args.scene);
    if (args.substeps) scene.set_substeps(*args.substeps);
    if (scene.pendulum) {
        fmt::print(stderr, "{}: bench runs particle scenes; a pendulum scene has no world to time\n", args.scene);
        return kExitScene;
    }
    if ((args.passes || args.velocity_sweeps) && !scene.collisions) {
        fmt::print(stderr,
                   "{}: --passes and --velocity-sweeps set [collisions] keys, and the scene has no "
                   "[collisions]\n",
                   args.scene);
        return kExitScene;
    }
    if (args.passes) scene.collisions->passes = *args.passes;
    if (args.velocity_sweeps) scene.collisions->velocity_sweeps = *args.velocity_sweeps;
    std::vector<unsigned> counts = args.threads;
    if (counts.empty()) counts.push_back(vbx::ThreadPool::hardware_threads());
    if (args.kernels) {
        try {
            vbx::use_kernels(*args.kernels);
        } catch (const std::invalid_argument& e) {
            fmt::print(stderr, "bench: {}\n", e.what());
            return kExitScene; // bad flags
        }
    }
    if (args.box2d) {
        if (const std::string why = vbx::box2d_unsupported(scene); !why.empty()) {
            fmt::print(stderr, "{}: not comparable with Box2D: {}\n", args.scene, why);
            return kExitScene;
        }
    }
    fmt::print("{}\n", args.box2d ? vbx::kBenchEngineHeader : vbx::kBenchHeader);
    std::fflush(stdout);
    double vb_ms = 0.0, b2_ms = 0.0;
    // On a terminal, which run is going (stderr: stdout stays CSV).
    const bool progress = ::isatty(STDERR_FILENO) != 0;
    const std::size_t runs = static_cast<std::size_t>(args.repeat) * counts.size();
    std::size_t run_index = 0;
    for (int r = 0; r < args.repeat; ++r)
        for (unsigned t : counts) {
            if (progress)
                fmt::print(stderr, "bench: run {}/{}, {} thread(s), {} frames{}\n", ++run_index, runs, thread_count(t),
                           args.frames, args.box2d ? ", then Box2D" : "");
            const vbx::BenchRow v = vbx::bench_scene(scene, args.frames, thread_count(t));
            fmt::print("{}{}\n", args.box2d ? "verletbox," : "", vbx::bench_csv_row(v));
            std::fflush(stdout);
            if (!args.box2d) continue;
            const vbx::BenchRow b = vbx::bench_box2d(scene, args.frames);
            fmt::print("box2d,{}\n", vbx::bench_csv_row(b));
            std::fflush(stdout);
            vb_ms = v.ms_per_frame; // the last pair, measured side by side
            b2_ms = b.ms_per_frame;
        }
    if (args.box2d)
        fmt::print(stderr, "ratio: verletbox {:.1f}x faster than box2d ({:.3f} vs {:.3f} ms per frame, last pair)\n",
                   b2_ms / vb_ms, vb_ms, b2_ms);
    return 0;
}

int run(RunArgs args) {
    const vbx::Scene scene = vbx::load_scene_file(args.scene);
    // The scene's [output] paths stand in for flags that were not given.
    const char* csv_what = args.state_csv.empty() ? "[output] state_csv" : "--state-csv";
    const char* json_what = args.summary_json.empty() ? "[output] summary_json" : "--summary-json";
    if (args.state_csv.empty()) args.state_csv = scene.output.state_csv;
    if (args.summary_json.empty()) args.summary_json = scene.output.summary_json;
    if (args.duration) vbx::steps_for_time(scene, *args.duration, "--duration", true);
    if (!args.video.empty() && vbx::VideoPipe::container_for(args.video).empty())
        throw vbx::UsageError("--video " + args.video + ": the file must end in .mp4, .mkv or .mov");
    vbx::OutputPaths paths;
    paths.input(args.scene, "scene file");
    paths.file(args.state_csv, csv_what);
    if (args.summary_json != "-") paths.file(args.summary_json, json_what);
    paths.folder(args.out_dir, "--out");
    paths.file(args.video, "--video");
    paths.prepare();
    prepare_frame_folder(args.out_dir, args.overwrite);
    for (const vbx::Advisory& a : vbx::advisories(scene))
        if (a.warning) fmt::print(stderr, "{}: warning: {}\n", args.scene, a.text);

    vbx::RunOptions options;
    options.duration = args.duration;
    options.state_csv = args.state_csv;
    options.progress = !args.quiet && ::isatty(STDERR_FILENO);
    options.threads = thread_count(args.threads);
    options.frames_dir = args.out_dir;
    options.video = args.video;
    options.gl = args.gl;
    if (!args.video.empty() && !vbx::VideoPipe::available()) {
        fmt::print(stderr, "verletbox: --video needs ffmpeg on PATH (Debian: apt-get install ffmpeg)\n");
        return kExitScene;
    }
    options.stop = &g_stop;
    options.warn = [&](const std::string& text) { fmt::print(stderr, "{}: warning: {}\n", args.scene, text); };
    // Opened now: an unwritable place fails before the first step, not after the run.
    std::unique_ptr<vbx::AtomicFile> summary_file;
    if (!args.summary_json.empty() && args.summary_json != "-")
        summary_file = std::make_unique<vbx::AtomicFile>(args.summary_json);
    g_stop_gently = true;
    const vbx::RunSummary summary = vbx::run_scene(scene, options);
    g_stop_gently = false;
    if (summary.interrupted) {
        fmt::print(stderr, "{}: interrupted at t = {:g} s: {} complete frame(s) written, no partial files\n",
                   args.scene, summary.final_time, summary.frames_written);
        return kExitInterrupted;
    }

    const std::string json = vbx::summary_json(summary);
    if (args.summary_json == "-") {
        fmt::print("{}", json);
    } else if (summary_file) {
        summary_file->stream() << json;
        summary_file->commit();
    }
    if (!args.quiet && args.summary_json != "-") {
        fmt::print("{}: {} steps to t = {:g} s, energy {:.6g} -> {:.6g} J, state {}\n", args.scene, summary.steps,
                   summary.final_time, summary.energy_initial, summary.energy_final, summary.state_hash);
        if (summary.timing) {
            const vbx::RenderTiming& t = *summary.timing;
            fmt::print("{} frames at {:.1f} frames/s: simulate {:.2f} s, render + read back {:.2f} s, encode {:.2f} s "
                       "(on workers), waiting for encoders {:.2f} s\n",
                       summary.frames_written, static_cast<double>(summary.frames_written) / summary.wall_seconds,
                       t.simulate, t.render, t.encode, t.wait);
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction was {};
        if (::sigaction(sig, nullptr, &was) == 0 && was.sa_handler == SIG_IGN)
            continue; // nohup, `cmd &`: still ignored
        std::signal(sig, on_signal);
    }
    CLI::App app{"verletbox: a headless 2D circle-collision sandbox"};
    app.require_subcommand(1);
    app.footer("Examples:\n  verletbox check scenes/galton.toml\n  verletbox run scenes/galton.toml --out frames\n"
               "  verletbox golden check golden.toml\n"
               "verletbox COMMAND --help lists a command's flags, with examples.");
    app.set_version_flag("--version",
                         std::string("verletbox ") + VERLETBOX_VERSION + " (commit " + VERLETBOX_COMMIT + "; kernels " +
                             std::string(vbx::name_of(vbx::best_kernels())) + ")",
                         "Print the version and the commit it was built from");

    std::string check_path;
    auto* check_cmd = app.add_subcommand("check", "Validate a scene and print what it models");
    check_cmd->footer("Examples:\n  verletbox check scenes/galton.toml");
    check_cmd->add_option("scene", check_path, "Scene file (TOML)")->required()->option_text("FILE");

    RunArgs run_args;
    auto* run_cmd = app.add_subcommand("run", "Run a scene");
    run_cmd->footer("Examples:\n  verletbox run scenes/drop.toml --out frames --summary-json run.json\n  verletbox "
                    "run scenes/galton.toml --video galton.mp4 --threads 2");
    run_cmd->add_option("scene", run_args.scene, "Scene file (TOML)")->required()->option_text("FILE");
    run_cmd->add_option("--state-csv", run_args.state_csv, "Write t,id,x,y,vx,vy per particle per frame")
        ->option_text("FILE");
    run_cmd->add_option("--summary-json", run_args.summary_json, "Write the run summary as JSON ('-': stdout)")
        ->option_text("FILE|-");
    run_cmd->add_option("--duration", run_args.duration, "Override the scene's duration, s")
        ->check(kFinite)
        ->option_text("T");
    run_cmd->add_option("--out", run_args.out_dir, "Render frames to DIR/frame_000000.png, …")->option_text("DIR");
    run_cmd->add_option("--video", run_args.video, "Render frames into a video file through ffmpeg")
        ->option_text("FILE");
    run_cmd->add_option("--threads", run_args.threads, "Threads for the collision stages (default: all)")
        ->check(CLI::Range(1u, 256u))
        ->option_text("N");
    add_gl_option(run_cmd, run_args.gl);
    run_cmd->add_flag("--quiet,-q", run_args.quiet, "No progress line and no closing summary line");
    run_cmd->add_flag("--overwrite", run_args.overwrite, "Remove the frames an earlier run left in the --out folder");

    DiffArgs diff_args;
    auto* diff_cmd =
        app.add_subcommand("diff", "Compare two PNGs (pixelmatch 7 semantics); exit 0 same, 1 differ, 2 error");
    diff_cmd->footer("Examples:\n  verletbox diff expected.png actual.png --diff-out diff.png\n  verletbox diff "
                     "a.png b.png --threshold 0.05 --max-diff-pixels 10 --json");
    diff_cmd->add_option("a", diff_args.a, "First PNG (the reference)")->required()->option_text("FILE");
    diff_cmd->add_option("b", diff_args.b, "Second PNG")->required()->option_text("FILE");
    diff_cmd->add_option("--threshold", diff_args.threshold, "YIQ threshold, 0 to 1 (default 0.1)")
        ->check(kFinite & CLI::Range(0.0, 1.0))
        ->option_text("X");
    diff_cmd->add_flag("--include-aa", diff_args.include_aa, "Count anti-aliased pixels as differences");
    diff_cmd->add_option("--mask", diff_args.mask, "PNG of the same size: non-black pixels are ignored")
        ->option_text("FILE");
    diff_cmd->add_option("--diff-out", diff_args.diff_out, "Write the diff image: red differs, yellow anti-aliasing")
        ->option_text("FILE");
    diff_cmd->add_flag("--json", diff_args.json, "Print one JSON object");
    diff_cmd->add_option("--max-diff-pixels", diff_args.max_pixels, "Pass with up to N mismatched pixels")
        ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40))
        ->option_text("N");
    diff_cmd->add_option("--max-diff-ratio", diff_args.max_ratio, "Pass with up to this ratio of mismatched pixels")
        ->check(kFinite & CLI::Range(0.0, 1.0))
        ->option_text("X");
    diff_cmd
        ->add_option("--max-pixels", diff_args.image_pixels, "Largest image read, pixels (default 67108864 = 64 MP)")
        ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 32))
        ->option_text("N");

    std::string frame_scene, frame_out;
    double frame_time = 0.0;
    auto* frame_cmd = app.add_subcommand("frame", "Render the scene at one time into one PNG");
    frame_cmd->footer(
        "\nExamples:\n  verletbox frame scenes/galton.toml --time 4 --out galton.png --width 480 --height 640");
    frame_cmd->add_option("scene", frame_scene, "Scene file (TOML)")->required()->option_text("FILE");
    frame_cmd->add_option("--time", frame_time, "Time to render, s (default 0)")
        ->check(kFinite & CLI::Range(0.0, 1e9))
        ->option_text("T");
    frame_cmd->add_option("--out", frame_out, "PNG file to write")->required()->option_text("FILE");
    int frame_width = 0, frame_height = 0;
    vbx::GlBackend frame_gl = vbx::default_gl_backend();
    add_gl_option(frame_cmd, frame_gl);
    frame_cmd->add_option("--width", frame_width, "Image width, pixels (default: the scene's)")
        ->check(CLI::Range(16, 16384))
        ->option_text("N");
    frame_cmd->add_option("--height", frame_height, "Image height, pixels (default: the scene's)")
        ->check(CLI::Range(16, 16384))
        ->option_text("N");

    BenchArgs bench_args;
    auto* bench_cmd = app.add_subcommand("bench", "Time a scene and print CSV: one row per run");
    bench_cmd->footer("Examples:\n  verletbox bench scenes/pile_5k.toml --frames 60 --threads 1,2 > bench.csv\n  "
                      "verletbox bench scenes/galton.toml --box2d");
    bench_cmd->add_option("scene", bench_args.scene, "Scene file (TOML)")->required()->option_text("FILE");
    bench_cmd->add_option("--frames", bench_args.frames, "Frames to run (default 60)")
        ->check(CLI::Range(1, 1000000))
        ->option_text("N");
    bench_cmd->add_option("--threads", bench_args.threads, "Thread counts, e.g. --threads 1,2 (default: all)")
        ->delimiter(',')
        ->check(CLI::Range(1u, 256u))
        ->option_text("N,N,...");
    bench_cmd->add_option("--repeat", bench_args.repeat, "Runs of each thread count (default 1)")
        ->check(CLI::Range(1, 1000))
        ->option_text("N");
    bench_cmd->add_flag("--box2d", bench_args.box2d, "Time Box2D 2.4.1 on the same scene after each run");
    bench_cmd
        ->add_option("--substeps", bench_args.substeps,
                     "Steps a frame instead of the scene's (1-10000, as the scene key), over the same frames "
                     "(h = frame interval / N)")
        ->check(CLI::Range(1, 10000))
        ->option_text("N");
    bench_cmd
        ->add_option("--passes", bench_args.passes,
                     "Relaxation passes a step instead of the scene's [collisions] passes (1-1000, as the key)")
        ->check(CLI::Range(1, 1000))
        ->option_text("N");
    bench_cmd
        ->add_option("--velocity-sweeps", bench_args.velocity_sweeps,
                     "Velocity sweeps a step instead of the scene's [collisions] velocity_sweeps (1-1000, as the key)")
        ->check(CLI::Range(1, 1000))
        ->option_text("N");
    {
        std::map<std::string, vbx::Kernels> names;
        for (std::string_view n : vbx::names_of<vbx::Kernels>()) names.emplace(n, *vbx::from_name<vbx::Kernels>(n));
        bench_cmd
            ->add_option("--kernels", bench_args.kernels,
                         "Instruction set of the hot loops (default: the best this CPU runs; same results)")
            ->transform(CLI::CheckedTransformer(names))
            ->option_text("baseline|x86-64-v3");
    }

    std::string compare_scene, compare_out, compare_json;
    std::int64_t compare_frames = 0;
    unsigned compare_threads = 0;
    auto* compare_cmd = app.add_subcommand("compare", "Run the scene in verletbox and in Box2D 2.4.1 and compare");
    compare_cmd->footer("Examples:\n  verletbox compare scenes/head_on.toml --json head_on.json --out side_by_side");
    compare_cmd->add_option("scene", compare_scene, "Scene file (TOML)")->required()->option_text("FILE");
    compare_cmd->add_option("--out", compare_out, "Side-by-side frames: verletbox | Box2D | difference")
        ->option_text("DIR");
    compare_cmd->add_option("--json", compare_json, "Write the comparison as JSON")->option_text("FILE");
    compare_cmd->add_option("--frames", compare_frames, "Frames to run (default: the scene's duration)")
        ->check(CLI::Range(1, 10000000))
        ->option_text("N");
    compare_cmd->add_option("--threads", compare_threads, "verletbox's threads (default: all)")
        ->check(CLI::Range(1u, 256u))
        ->option_text("N");
    bool compare_overwrite = false;
    vbx::GlBackend compare_gl = vbx::default_gl_backend();
    add_gl_option(compare_cmd, compare_gl);
    compare_cmd->add_flag("--overwrite", compare_overwrite,
                          "Remove the frames an earlier run left in the --out folder");

    GoldenArgs golden_args;
    auto* golden_cmd = app.add_subcommand("golden", "Golden-image tests of a project's scenes (a TOML manifest)");
    golden_cmd->require_subcommand(1);
    auto* golden_check_cmd = golden_cmd->add_subcommand(
        "check", "Render each image of MANIFEST and diff it against its reference; exit 0 pass, 1 fail, 2 error");
    golden_check_cmd->footer("Examples:\n  verletbox golden check golden.toml --junit golden.xml");
    golden_check_cmd->add_option("manifest", golden_args.manifest, "Golden manifest (TOML)")
        ->required()
        ->option_text("FILE");
    golden_check_cmd
        ->add_option("--out", golden_args.out,
                     "Folder for NAME.actual.png and NAME.diff.png on a failure (default: the manifest's)")
        ->option_text("DIR");
    golden_check_cmd->add_option("--junit", golden_args.junit, "Write the results as JUnit XML")->option_text("FILE");
    add_gl_option(golden_check_cmd, golden_args.gl);
    auto* golden_update_cmd = golden_cmd->add_subcommand(
        "update", "Render the images (all, or the NAMEs given) and write each reference that is new or changed");
    golden_update_cmd->footer("Examples:\n  verletbox golden update golden.toml marbles");
    golden_update_cmd->add_option("manifest", golden_args.manifest, "Golden manifest (TOML)")
        ->required()
        ->option_text("FILE");
    golden_update_cmd->add_option("names", golden_args.names, "Images to update (default: all)")
        ->option_text("NAME ...");
    add_gl_option(golden_update_cmd, golden_args.gl);

    vbx::ReportOptions report_options;
    auto* report_cmd = app.add_subcommand(
        "report", "Measure speed against error: work-precision, stability map, long energy runs, collisions");
    report_cmd->footer("Examples:\n  verletbox report --quick --out report\n  verletbox report --collisions "
                       "my_pile.toml --out pile_report");
    report_cmd->add_option("--out", report_options.out_dir, "Folder for index.md, CSVs and plots (default: report)")
        ->option_text("DIR");
    auto* scenes_opt = report_cmd
                           ->add_option("--scenes", report_options.scenes_dir,
                                        "Folder of the reference scenes and pile_5k.toml (default: ./scenes, else "
                                        "the ones installed beside the binary)")
                           ->option_text("DIR");
    report_cmd->add_flag("--quick", report_options.quick, "Fewer steps, frames and repeats (under a minute)");
    report_cmd
        ->add_option("--collisions", report_options.collisions_scene,
                     "Only the collision sweep against Box2D, on this scene (yours)")
        ->option_text("FILE");

    // An unknown command is named, with the closest one (CLI11 would only say that a
    // subcommand is required).
    if (argc > 1 && argv[1][0] != '-') {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            names.push_back(sub->get_name());
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            fmt::print(stderr, "verletbox: unknown command '{}'; did you mean '{}'? (commands: {})\n", argv[1],
                       closest(argv[1], names), fmt::join(names, ", "));
            return kExitScene;
        }
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitScene;
    }

    try {
        if (*check_cmd) return check(check_path);
        if (*run_cmd) return run(run_args);
        if (*bench_cmd) return bench(bench_args);
        if (*diff_cmd) return diff(diff_args);
        if (*golden_check_cmd) return golden(golden_args, false);
        if (*golden_update_cmd) return golden(golden_args, true);
        if (*report_cmd) {
            vbx::OutputPaths paths;
            if (!report_options.collisions_scene.empty()) {
                paths.input(report_options.collisions_scene, "scene file");
            } else {
                if (scenes_opt->count() == 0) report_options.scenes_dir = default_scenes_dir();
                paths.input(report_options.scenes_dir, "scenes folder");
            }
            paths.folder(report_options.out_dir, "--out");
            paths.check(); // the report makes its folder once its scenes are read
            report_options.progress = &std::cerr;
            vbx::write_report(report_options);
            return 0;
        }
        if (*compare_cmd) {
            const vbx::Scene scene = vbx::load_scene_file(compare_scene);
            if (const std::string why = vbx::box2d_unsupported(scene); !why.empty()) {
                fmt::print(stderr, "{}: not comparable with Box2D: {}\n", compare_scene, why);
                return kExitScene;
            }
            vbx::OutputPaths paths;
            paths.input(compare_scene, "scene file");
            paths.folder(compare_out, "--out");
            paths.file(compare_json, "--json");
            paths.prepare();
            prepare_frame_folder(compare_out, compare_overwrite);
            std::unique_ptr<vbx::AtomicFile> json_file;
            if (!compare_json.empty()) json_file = std::make_unique<vbx::AtomicFile>(compare_json);
            vbx::CompareOptions options;
            options.frames = compare_frames;
            options.out_dir = compare_out;
            options.threads = thread_count(compare_threads);
            options.gl = compare_gl;
            if (::isatty(STDERR_FILENO)) options.progress = &std::cerr;
            const vbx::CompareResult result = vbx::compare_scene(scene, options);
            fmt::print("{}", vbx::compare_table(scene, result));
            if (json_file) {
                json_file->stream() << vbx::compare_json(scene, result);
                json_file->commit();
            }
            return 0;
        }
        if (*frame_cmd) {
            vbx::Scene scene = vbx::load_scene_file(frame_scene);
            vbx::RenderDef render = scene.render.value_or(vbx::RenderDef{});
            if (frame_width > 0) render.width = frame_width;
            if (frame_height > 0) render.height = frame_height;
            scene.render = render;
            vbx::steps_for_time(scene, frame_time, "--time", false);
            vbx::OutputPaths paths;
            paths.input(frame_scene, "scene file");
            paths.file(frame_out, "--out");
            paths.prepare();
            vbx::render_frame_at(scene, frame_time, frame_out, vbx::ThreadPool::hardware_threads(),
                                 ::isatty(STDERR_FILENO) != 0, frame_gl);
            return 0;
        }
    } catch (const vbx::SceneError& e) {
        fmt::print(stderr, "{}\n", e.what());
        return kExitScene;
    } catch (const vbx::UsageError& e) {
        fmt::print(stderr, "verletbox: {}\n", e.what());
        return kExitScene;
    } catch (const vbx::RunError& e) {
        fmt::print(stderr, "{}: run stopped: {}\n", *bench_cmd ? bench_args.scene : run_args.scene, e.what());
        return kExitRun;
    } catch (const std::exception& e) {
        fmt::print(stderr, "verletbox: {}\n", e.what());
        return kExitIo;
    }
    return kExitScene;
}
