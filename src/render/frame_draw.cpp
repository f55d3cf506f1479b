#include "frame_draw.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <verletbox/world.h>

namespace vbx {

namespace {

using Rgba = std::array<std::uint8_t, 4>;

Rgba rgb(double r, double g, double b) {
    auto c = [](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return {c(r), c(g), c(b), 255};
}

// HSV with s = 0.6, v = 0.95; hues spaced by the golden ratio so neighbours in id differ.
Rgba hue(double h) {
    h = h - std::floor(h);
    const double s = 0.6, v = 0.95, c = v * s, x = c * (1.0 - std::abs(std::fmod(h * 6.0, 2.0) - 1.0)), m = v - c;
    const int sector = static_cast<int>(h * 6.0) % 6;
    const double r[] = {c, x, 0, 0, x, c}, g[] = {x, c, c, x, 0, 0}, b[] = {0, 0, x, c, c, x};
    return rgb(r[sector] + m, g[sector] + m, b[sector] + m);
}

constexpr double kGolden = 0.6180339887498949;

// Slow to fast: dark blue, cyan, green, yellow, red.
Rgba speed_colour(double t) {
    static constexpr double stops[5][3] = {
        {0.15, 0.2, 0.6}, {0.1, 0.7, 0.85}, {0.3, 0.8, 0.3}, {0.95, 0.85, 0.2}, {0.9, 0.25, 0.15}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int k = std::min(3, static_cast<int>(t));
    const double u = t - k;
    return rgb(stops[k][0] + u * (stops[k + 1][0] - stops[k][0]), stops[k][1] + u * (stops[k + 1][1] - stops[k][1]),
               stops[k][2] + u * (stops[k + 1][2] - stops[k][2]));
}

const Rgba kStatic = {150, 150, 160, 255};
const Rgba kSpring = {200, 200, 210, 255};
const Rgba kAnchor = {230, 230, 235, 255};

DrawCircle circle(double x, double y, double r, Rgba c, bool ring) {
    return {static_cast<float>(x),
            static_cast<float>(y),
            static_cast<float>(r),
            {c[0], c[1], c[2], c[3]},
            ring ? 1.0f : 0.0f};
}

DrawLine line(Vec2 a, Vec2 b, Rgba c) {
    return {static_cast<float>(a.x),
            static_cast<float>(a.y),
            static_cast<float>(b.x),
            static_cast<float>(b.y),
            {c[0], c[1], c[2], c[3]}};
}

} // namespace

double speed_scale(const Scene& s) {
    double v = s.forces.gravity ? std::sqrt(2.0 * length(*s.forces.gravity) * s.height) : 0.0;
    for (const ParticleDef& p : s.particles) v = std::max(v, length(p.velocity));
    return std::max(v, 1.0);
}

FrameDraw frame_for_world(const Scene& s, const World& w, double pixel) {
    const bool speed = s.render && s.render->color == ColorMode::speed;
    return frame_for_state(s, w.positions(), speed ? w.velocities() : std::span<const double>{}, pixel);
}

FrameDraw frame_for_state(const Scene& s, std::span<const double> x, std::span<const double> v, double pixel) {
    FrameDraw f;
    auto at = [&](std::size_t i) { return Vec2{x[2 * i], x[2 * i + 1]}; };
    const ColorMode mode = s.render ? s.render->color : ColorMode::particle;
    const double vmax = speed_scale(s);
    const std::size_t n = x.size() / 2;
    for (const Spring& sp : s.forces.springs) f.lines.push_back(line(at(sp.a), at(sp.b), kSpring));
    for (const AnchorSpring& a : s.forces.anchors) f.lines.push_back(line(a.anchor, at(a.particle), kSpring));
    f.circles.reserve(n + s.forces.anchors.size());
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleDef& p = s.particles[i];
        Rgba c;
        if (p.fixed)
            c = kStatic;
        else if (mode == ColorMode::speed && !v.empty())
            c = speed_colour(std::hypot(v[2 * i], v[2 * i + 1]) / vmax);
        else if (mode == ColorMode::group)
            c = hue(0.08 + kGolden * p.group);
        else
            c = hue(0.08 + kGolden * static_cast<double>(i));
        f.circles.push_back(circle(x[2 * i], x[2 * i + 1], p.radius, c, p.fixed));
    }
    for (const AnchorSpring& a : s.forces.anchors)
        f.circles.push_back(circle(a.anchor.x, a.anchor.y, 3.0 * pixel, kAnchor, true));
    return f;
}

FrameDraw frame_for_pendulum(const Scene& s, double theta, double pixel) {
    const PendulumDef& p = *s.pendulum;
    const Vec2 bob = p.pivot + p.length * Vec2{std::sin(theta), -std::cos(theta)};
    FrameDraw f;
    f.lines.push_back(line(p.pivot, bob, kSpring));
    f.circles.push_back(circle(p.pivot.x, p.pivot.y, 3.0 * pixel, kAnchor, true));
    f.circles.push_back(circle(bob.x, bob.y, p.bob_radius, hue(0.08), false));
    return f;
}

} // namespace vbx
