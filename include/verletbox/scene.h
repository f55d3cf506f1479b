#pragma once
// A scene as plain data: what a scene file declares, after validation. The CLI, the tests and
// the benchmarks all start from here.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <verletbox/collision_def.h>
#include "forces.h"
#include "integrators.h"
#include "pendulum.h"
#include <verletbox/vec2.h>

namespace vbx {

struct ParticleDef {
    Vec2 position;       // m
    Vec2 velocity;       // m/s
    double mass = 1.0;   // kg
    double radius = 0.1; // m
    std::uint32_t group = 0;
    bool fixed = false;       // a static circle: never moves, feels no force
    double restitution = 0.0; // e, 0–1: the share of approach speed a contact gives back
    double friction = 0.0;    // μ ≥ 0: Coulomb friction at contacts (circles slide, never roll)
};

enum class ColorMode { particle, speed, group };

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

struct Scene {
    std::string source = "<scene>";     // file name, for messages
    double width = 10.0, height = 10.0; // world window [0, width] × [0, height], m, y up
    double h = 0.01;                    // time step, s
    double duration = 1.0;              // s
    int substeps = 1;                   // steps per output frame
    IntegratorSettings integrator;
    std::vector<ParticleDef> particles;
    ForceSet forces;
    std::optional<PendulumDef> pendulum; // a 1-DOF angle scene instead of particles
    std::optional<CollisionDef> collisions;
    std::optional<RenderDef> render;
    OutputDef output;
    Box2dDef box2d;

    /// Number of steps the duration needs, rounded to the nearest whole step.
    std::int64_t steps() const;
    /// Time between output frames, s.
    double frame_interval() const { return h * substeps; }
};

std::string_view color_mode_name(ColorMode c);

} // namespace vbx
