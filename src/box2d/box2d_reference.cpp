#include "box2d_reference.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <box2d/box2d.h>

#include "forces.h"

namespace vbx {

std::string box2d_unsupported(const Scene& s) {
    if (s.pendulum) return "a pendulum scene is a 1-DOF angle system, not bodies: Box2D has nothing to simulate";
    return {};
}

Box2dLimits box2d_limits() { return {b2_maxTranslation, b2_linearSlop, b2_polygonRadius}; }

struct Box2dWorld::Impl {
    explicit Impl(const Scene& s) : scene(s), world(b2Vec2(0.0f, 0.0f)) {
        const Vec2 g = s.forces.gravity.value_or(Vec2{});
        world.SetGravity(b2Vec2(static_cast<float>(g.x), static_cast<float>(g.y)));
        world.SetAllowSleeping(false);
        world.SetContinuousPhysics(s.box2d.continuous);
        // Everything but gravity is applied by hand each step, from verletbox's force code.
        forces = s.forces;
        forces.gravity.reset();
        const std::size_t n = s.particles.size();
        bodies.reserve(n);
        mass.reserve(n);
        fixed.reserve(n);
        // Without [collisions] (or with circles = false) the bodies pass through each other:
        // Box2D then checks the forces and the integration alone.
        const bool collide = s.collisions && s.collisions->circles;
        for (const ParticleDef& p : s.particles) {
            b2BodyDef bd;
            bd.type = p.fixed ? b2_staticBody : b2_dynamicBody;
            bd.position.Set(static_cast<float>(p.position.x), static_cast<float>(p.position.y));
            bd.linearVelocity.Set(static_cast<float>(p.velocity.x), static_cast<float>(p.velocity.y));
            bd.fixedRotation = true;
            bd.allowSleep = false;
            b2Body* body = world.CreateBody(&bd);
            b2CircleShape circle;
            circle.m_radius = static_cast<float>(p.radius);
            b2FixtureDef fd;
            fd.shape = &circle;
            fd.density = static_cast<float>(p.mass / (std::numbers::pi * p.radius * p.radius)); // m = ρπr²
            // The same contact physics: Box2D combines friction by the geometric mean and
            // restitution by the maximum, as verletbox does; one restitution threshold.
            fd.friction = static_cast<float>(p.friction);
            fd.restitution = static_cast<float>(p.restitution);
            if (s.collisions) fd.restitutionThreshold = static_cast<float>(s.collisions->restitution_threshold);
            if (!collide) fd.filter.maskBits = 0;
            body->CreateFixture(&fd);
            bodies.push_back(body);
            mass.push_back(p.mass);
            radius.push_back(p.radius);
            fixed.push_back(p.fixed ? 1 : 0);
        }
        if (s.collisions && s.collisions->window) {
            b2BodyDef bd; // static
            b2Body* walls = world.CreateBody(&bd);
            const float w = static_cast<float>(s.width), h = static_cast<float>(s.height);
            const b2Vec2 corners[4] = {{0.0f, 0.0f}, {w, 0.0f}, {w, h}, {0.0f, h}};
            for (int i = 0; i < 4; ++i) {
                b2EdgeShape edge;
                edge.SetTwoSided(corners[i], corners[(i + 1) % 4]);
                b2FixtureDef fd;
                fd.shape = &edge;
                fd.friction = static_cast<float>(s.collisions->wall_friction);
                fd.restitution = static_cast<float>(s.collisions->wall_restitution);
                fd.restitutionThreshold = static_cast<float>(s.collisions->restitution_threshold);
                walls->CreateFixture(&fd);
            }
        }
        xy.resize(2 * n);
        v.resize(2 * n);
        f.resize(2 * n);
        read_state();
    }

    void read_state() {
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            const b2Vec2 p = bodies[i]->GetPosition(), u = bodies[i]->GetLinearVelocity();
            xy[2 * i] = p.x;
            xy[2 * i + 1] = p.y;
            v[2 * i] = u.x;
            v[2 * i + 1] = u.y;
        }
    }

    void step(double dt) {
        if (!forces.empty()) {
            std::fill(f.begin(), f.end(), 0.0);
            accumulate_forces(forces, t, {xy, v, mass, fixed}, f);
            for (std::size_t i = 0; i < bodies.size(); ++i)
                if (!fixed[i])
                    bodies[i]->ApplyForceToCenter(
                        b2Vec2(static_cast<float>(f[2 * i]), static_cast<float>(f[2 * i + 1])), true);
        }
        world.Step(static_cast<float>(dt), scene.box2d.velocity_iterations, scene.box2d.position_iterations);
        t += dt;
        read_state();
    }

    const Scene& scene;
    b2World world;
    ForceSet forces;
    std::vector<b2Body*> bodies;
    std::vector<double> mass, radius, xy, v, f;
    std::vector<std::uint8_t> fixed;
    double t = 0.0;
};

Box2dWorld::Box2dWorld(const Scene& scene) {
    if (const std::string why = box2d_unsupported(scene); !why.empty()) throw std::invalid_argument(why);
    impl_ = std::make_unique<Impl>(scene);
}

Box2dWorld::~Box2dWorld() = default;

void Box2dWorld::step_frame() {
    const int n = impl_->scene.box2d.substeps;
    const double dt = impl_->scene.frame_interval() / n;
    for (int k = 0; k < n; ++k) impl_->step(dt);
    t_ = impl_->t;
}

std::size_t Box2dWorld::size() const { return impl_->bodies.size(); }
std::span<const double> Box2dWorld::positions() { return impl_->xy; }
std::span<const double> Box2dWorld::velocities() { return impl_->v; }

double Box2dWorld::kinetic_energy() {
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        if (!impl_->fixed[i])
            e += 0.5 * impl_->mass[i] * (impl_->v[2 * i] * impl_->v[2 * i] + impl_->v[2 * i + 1] * impl_->v[2 * i + 1]);
    return e;
}

OverlapStats Box2dWorld::overlap_stats() {
    const Scene& s = impl_->scene;
    if (!s.collisions || !s.collisions->circles) return {}; // bodies that pass through each other
    return overlap_stats_of(impl_->xy, impl_->radius, impl_->fixed);
}

} // namespace vbx
