#pragma once
// A scene as plain data: what a scene file declares, after validation. The CLI, the tests and
// the benchmarks all start from here. A scene is a world definition (verletbox/world_def.h)
// plus how long to run it, how to draw it, where to write it and how Box2D runs it.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <verletbox/pendulum_def.h>
#include <verletbox/world_def.h>

namespace vbx {

enum class ColorMode { particle, speed, group };

template <>
struct EnumNames<ColorMode> {
    static constexpr EnumName<ColorMode> rows[] = {
        {ColorMode::particle, "particle"}, {ColorMode::speed, "speed"}, {ColorMode::group, "group"}};
};

/// How frames will look.
struct RenderDef {
    int width = 800, height = 800;       // pixels
    std::uint32_t background = 0x101018; // 0xRRGGBB
    ColorMode color = ColorMode::particle;
};

/// How the Box2D reference runs this scene (`verletbox compare`, `bench --box2d`).
struct Box2dDef {
    int velocity_iterations = 8;
    int position_iterations = 3;
    int substeps = 1;       // Box2D steps per frame (Box2D is tuned for 60 Hz steps)
    bool continuous = true; // Box2D's continuous collision (time of impact) against static bodies
};

/// Where `run` writes when no flag says otherwise. Given relative to the scene file's folder
/// (absolute paths and ".." refused); stored resolved against it.
struct OutputDef {
    std::string state_csv;    // empty: none
    std::string summary_json; // empty: none
};

struct Scene : WorldDef {
    std::string source = "<scene>";      // file name, for messages
    double duration = 1.0;               // s
    int substeps = 1;                    // steps per output frame
    std::optional<PendulumDef> pendulum; // a 1-DOF angle scene instead of particles
    std::optional<RenderDef> render;
    OutputDef output;
    Box2dDef box2d;

    /// Number of steps the duration needs, rounded to the nearest whole step.
    std::int64_t steps() const;
    /// Time between output frames, s.
    double frame_interval() const { return h * substeps; }
    /// `n` steps a frame over the same frames: h becomes frame_interval() / n (the speed
    /// against error of a step count, as `bench --substeps` and the report's sweep run it).
    /// Throws std::invalid_argument for n < 1.
    void set_substeps(int n) {
        if (n < 1) throw std::invalid_argument("substeps must be at least 1");
        h = frame_interval() / n;
        substeps = n;
    }
};

inline std::string_view color_mode_name(ColorMode c) { return name_of(c); }

} // namespace vbx
