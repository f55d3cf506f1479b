#pragma once
// What a particle world is made of, as plain data: circles, the forces on them, the integrator,
// the step, the contacts and the window. A scene file is read into one (verletbox/scene.h);
// a program can fill one in directly (examples/world_in_code.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <verletbox/collision_def.h>
#include <verletbox/force_def.h>
#include <verletbox/integrator_def.h>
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

struct WorldDef {
    double width = 10.0, height = 10.0; // the window [0, width] × [0, height], m, y up
    double h = 0.01;                    // time step, s
    IntegratorSettings integrator;      // velocity_forces is set from `forces` by World
    std::vector<ParticleDef> particles;
    ForceSet forces;
    std::optional<CollisionDef> collisions; // none: circles pass through each other and the walls
};

/// Why `def` cannot make a world, or empty when it can: the checks World's constructor makes
/// (positive finite sizes and step, masses and radii, e in [0, 1], μ ≥ 0, spring and anchor
/// indices in range, forces the method can evaluate). Scene files get the same checks with
/// file, line and column (verletbox/scene_load.h).
std::string check_world_def(const WorldDef& def);

} // namespace vbx
