#pragma once
// Running a scene from start to end: the particle world or the angle pendulum, with the state
// written per frame and a summary at the end. Shared by the CLI, the tests and the benchmarks.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <verletbox/render.h> // GlBackend
#include <verletbox/scene.h>

#include "relax.h" // OverlapStats

namespace vbx {

/// The window, s, at the end of a run over which the settled kinetic energy is averaged.
inline constexpr double kSettleWindow = 1.0;
/// Overlap, as a fraction of the smaller radius, that the separation before the first step may
/// leave without a warning (separation_warning). One that settles leaves rounding: under 1e-9
/// in the lattices and random jams of docs/physics.md "Contacts" (5e-11 m of r = 0.5 m); a
/// millionth is far above that and far below anything a frame shows.
inline constexpr double kSeparationLeftOverlap = 1e-6;

struct RunOptions {
    std::optional<double> duration;          // overrides the scene's, s
    std::string state_csv;                   // empty: no state file
    bool progress = false;                   // a progress line on stderr (the CLI sets it on terminals)
    unsigned threads = 1;                    // collision-stage threads; results are the same for any count
    std::string frames_dir;                  // render DIR/frame_000000.png, … (empty: no frames)
    std::string video;                       // pipe frames to ffmpeg into this file (empty: no video)
    unsigned encode_threads = 2;             // PNG workers
    const std::atomic<bool>* stop = nullptr; // once true: finish the frame in hand, then stop
    GlBackend gl = default_gl_backend();     // where frames get their OpenGL context
    /// Told, before the first step, what the run cannot promise (separation_warning); the CLI
    /// prints it. Empty: not told.
    std::function<void(const std::string&)> warn;
};

/// Where a rendered run's time went, s (encode is summed over the PNG workers).
struct RenderTiming {
    double simulate = 0.0, render = 0.0, readback = 0.0, encode = 0.0, wait = 0.0;
};

struct PendulumResult {
    double period_numeric = 0.0;           // 2 × first crossing of w = 0 (slides' formula, from rest)
    double period_numeric_crossings = 0.0; // from consecutive crossings (start-up error cancels)
    double period_exact = 0.0;             // AGM form
    double period_small_angle = 0.0;       // 2π√(l/g)
    std::size_t crossings = 0;
};

struct RunSummary {
    std::string scene, integrator;
    std::size_t particles = 0;
    std::int64_t steps = 0;
    double final_time = 0.0;
    std::string state_hash;
    double energy_initial = 0.0, energy_final = 0.0; // J (pendulum: bob mass × the angle system's energy)
    std::int64_t force_evaluations = 0;
    double wall_seconds = 0.0;
    std::optional<PendulumResult> pendulum;
    std::optional<OverlapStats> overlaps;        // scenes with collisions: at the end of the run
    std::optional<InitialSeparation> separation; // scenes with collisions: before the first step
    double kinetic_energy = 0.0;                 // J, at the end
    double kinetic_energy_last_s_mean = 0.0;     // J, mean over the frames of the last kSettleWindow
    std::int64_t frames_written = 0;             // rendered frames (PNG files or video frames)
    std::optional<RenderTiming> timing;          // when frames were rendered
    std::string gl_description;                  // which GL drew them
    bool interrupted = false;                    // stopped early by RunOptions::stop
};

/// For a world whose separation before the first step left circles overlapping by more than
/// kSeparationLeftOverlap of the smaller radius (at its cap, or where circles that cannot all
/// fit stopped moving): what is left and what the steps make of it, a warning's text. Empty
/// when it left only rounding.
std::string separation_warning(const World& world);

/// Run the scene to its end (or until options.stop). Throws RunError on non-finite state,
/// std::runtime_error on I/O or GL failure.
RunSummary run_scene(const Scene& scene, const RunOptions& options);

/// Run the scene to time t (rounded to a whole step; UsageError past the step limit) and
/// render that frame: RGBA8, top row first, at the scene's [render] size. `progress` shows
/// a progress line on stderr once stepping takes more than a second.
std::vector<std::uint8_t> render_at(const Scene& scene, double t, unsigned threads = 1, bool progress = false,
                                    GlBackend gl = default_gl_backend());
/// render_at, encoded and written to `png_path` (atomically).
void render_frame_at(const Scene& scene, double t, const std::string& png_path, unsigned threads = 1,
                     bool progress = false, GlBackend gl = default_gl_backend());

/// The summary as one JSON object (non-finite numbers as null).
std::string summary_json(const RunSummary& summary);

} // namespace vbx
