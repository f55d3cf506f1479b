#pragma once
// What a frame shows: the scene's circles, springs, anchors and pendulum rod as primitives for
// the renderer, coloured by particle, by speed or by group.
#include <span>

#include <verletbox/scene.h>

#include "render_gl.h"

namespace vbx {

class World;

/// The particle world at its current state. `pixel` is the size of one pixel in metres (markers
/// for anchors are drawn a few pixels wide whatever the zoom).
FrameDraw frame_for_world(const Scene& scene, const World& world, double pixel);
/// The scene's circles at the given positions (2N; velocities may be empty unless the colour
/// mode is speed): used for the Box2D side of a comparison.
FrameDraw frame_for_state(const Scene& scene, std::span<const double> xy, std::span<const double> v, double pixel);
/// The angle pendulum at angle θ: pivot, rod and bob.
FrameDraw frame_for_pendulum(const Scene& scene, double theta, double pixel);

/// The speed that maps to the top of the speed colour ramp: √(2|g|H) or the fastest initial
/// speed, at least 1 m/s; fixed per scene so colours do not flicker between frames.
double speed_scale(const Scene& scene);

} // namespace vbx
