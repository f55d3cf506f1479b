#pragma once
// The same scene in Box2D 2.4.1: the reference verletbox's collisions are checked against. All
// of Box2D lives behind this interface (box2d_reference.cpp is the only file that includes it).
//
// Mapping: circles → dynamic bodies (fixed rotation, the circle's friction and restitution,
// the scene's restitution threshold, density such that the mass matches, no sleeping); static
// circles → static bodies; the window → four static edges with the walls' friction and
// restitution (when the scene clamps to its window); gravity → the world's gravity; without
// [collisions] the bodies do not collide; every other declared force is computed by
// verletbox's own force code on Box2D's state and applied to the body centres each step.
// Box2D's own limits stay in: b2_maxTranslation (2 m per step), b2_linearSlop (0.005 m of
// overlap left at rest), the edges' 0.01 m skin (b2_polygonRadius).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <verletbox/scene.h>

#include "relax.h"

namespace vbx {

/// Why the scene cannot run in Box2D, or empty when it can.
std::string box2d_unsupported(const Scene& scene);

struct Box2dLimits {
    double max_translation, linear_slop, edge_skin; // m
};
Box2dLimits box2d_limits();

class Box2dWorld {
public:
    /// Throws std::invalid_argument with box2d_unsupported()'s message for a scene it cannot run.
    explicit Box2dWorld(const Scene& scene);
    ~Box2dWorld();
    Box2dWorld(const Box2dWorld&) = delete;
    Box2dWorld& operator=(const Box2dWorld&) = delete;

    /// One frame of the scene (its frame interval) in scene.box2d.substeps Box2D steps.
    void step_frame();
    double time() const { return t_; }
    std::size_t size() const;
    std::span<const double> positions();  // 2N, in particle id order, m
    std::span<const double> velocities(); // 2N, m/s
    double kinetic_energy();
    OverlapStats overlap_stats();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    double t_ = 0.0;
};

} // namespace vbx
