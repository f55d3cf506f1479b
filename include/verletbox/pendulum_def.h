#pragma once
// The pendulum of docs/physics.md "Pendulum": a 1-DOF angle system, θ'' = -(g/l) sin θ, as a scene
// declares it.
#include <verletbox/vec2.h>

namespace vbx {

struct PendulumDef {
    double length = 1.0; // l, m
    double g = 9.81;     // |g|, m/s²
    double theta0 = 0.0; // initial angle from the downward vertical, rad
    double omega0 = 0.0; // initial angular velocity w, rad/s
    Vec2 pivot;          // where the rod hangs from in the world, m (for drawing the bob)
    double bob_radius = 0.05;
    double bob_mass = 1.0;
};

} // namespace vbx
