#pragma once
// verletbox against Box2D on the same scene: per-frame and final differences for simple scenes,
// statistics for piles, wall time of each side, and side-by-side frames.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <verletbox/render.h> // GlBackend
#include <verletbox/scene.h>

#include "relax.h" // OverlapStats

namespace vbx {

struct CompareOptions {
    std::int64_t frames = 0;             // 0: the scene's duration
    std::string out_dir;                 // side-by-side frames (verletbox | Box2D | difference)
    unsigned threads = 1;                // verletbox's threads
    GlBackend gl = default_gl_backend(); // for the side-by-side frames
    std::ostream* progress = nullptr;    // a line about once a second
};

/// One engine's side of the comparison.
struct EngineStats {
    double wall_seconds = 0.0;                   // stepping only
    OverlapStats overlaps;                       // at the end
    double kinetic_per_circle = 0.0;             // J, at the end
    double kinetic_per_circle_last_s_mean = 0.0; // J, mean over the frames of the last second
    double com_height = 0.0;                     // mean y of the moving circles at the end, m
    double first_contact = -1.0;                 // s: first frame with a contact (pair or wall); -1: none
    double settle_time = -1.0;                   // s: from here on the rms speed stays below 1 cm/s; -1: not in the run
    double energy_initial = 0.0, energy_final = 0.0; // J: kinetic + gravity + springs
    double energy_last_s_mean = 0.0;                 // J: the same, mean over the frames of the last second
};

struct CompareResult {
    std::int64_t frames = 0;
    double frame_interval = 0.0;
    EngineStats verletbox, box2d;
    double max_position_error = 0.0; // max over frames and circles of ‖x_verletbox - x_box2d‖, m
    std::vector<double> frame_error; // per frame: max over circles of that distance, m
    std::vector<double> final_error; // per circle at the end, m
    std::vector<double> final_y_verletbox, final_y_box2d; // per circle (simple scenes), m
};

/// What `check` says about verletbox's step, said about Box2D's: its semi-implicit Euler at
/// frame_interval / box2d.substeps on the scene's stiffest spring (stable while hω < 2), its
/// b2_maxTranslation cap on the fastest circle's speed, and circles that move more than their
/// radius per step (Box2D's continuous collision covers static bodies only). Printed above
/// compare's table.
struct Box2dAdvisory {
    std::string text;
    bool warning = false;
};
std::vector<Box2dAdvisory> box2d_advisories(const Scene& scene);

/// Throws std::invalid_argument when Box2D cannot run the scene (the message says why).
CompareResult compare_scene(const Scene& scene, const CompareOptions& options);

/// The comparison as a Markdown table, with the Box2D limits that explain differences.
std::string compare_table(const Scene& scene, const CompareResult& result);
std::string compare_json(const Scene& scene, const CompareResult& result);

} // namespace vbx
