#include "compare.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include <verletbox/world.h>

#include "advisories.h"
#include "box2d_reference.h"
#include "forces.h"
#include "frame_draw.h"
#include "frame_output.h"
#include "label.h"
#include "render_gl.h"
#include "simulation.h"

namespace vbx {

namespace {

using Clock = std::chrono::steady_clock;

// Circles closer to a wall than this count as touching it: Box2D keeps them 0.01 m off the
// edge (its skin) less up to 0.005 m (its slop); verletbox puts them exactly on it.
constexpr double kWallTouch = 0.02;    // m
constexpr double kSettledSpeed = 0.01; // m/s, rms

struct Tracker {
    EngineStats stats;
    bool contact = false;
    double last_moving = 0.0;
    bool ever_moving = false;

    void observe(const Scene& s, double t, std::span<const double> x, std::span<const double> v,
                 const OverlapStats& o) {
        if (stats.first_contact < 0.0) {
            bool touch = o.contacts > 0;
            for (std::size_t i = 0; !touch && i < s.particles.size(); ++i) {
                const ParticleDef& p = s.particles[i];
                if (p.fixed) continue;
                touch = x[2 * i] - p.radius < kWallTouch || s.width - x[2 * i] - p.radius < kWallTouch ||
                        x[2 * i + 1] - p.radius < kWallTouch || s.height - x[2 * i + 1] - p.radius < kWallTouch;
            }
            if (touch) stats.first_contact = t;
        }
        double sum = 0.0;
        std::size_t moving = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            if (s.particles[i].fixed) continue;
            sum += v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1];
            ++moving;
        }
        if (moving > 0 && std::sqrt(sum / static_cast<double>(moving)) >= kSettledSpeed) {
            last_moving = t;
            ever_moving = true;
        }
    }

    void finish(const Scene& s, double frame, double end, std::span<const double> x, double kinetic,
                const OverlapStats& o) {
        stats.overlaps = o;
        double y = 0.0;
        std::size_t moving = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (!s.particles[i].fixed) {
                y += x[2 * i + 1];
                ++moving;
            }
        stats.com_height = moving ? y / static_cast<double>(moving) : 0.0;
        stats.kinetic_per_circle = moving ? kinetic / static_cast<double>(moving) : 0.0;
        // Still moving on the last frame: not settled within the run.
        stats.settle_time = !ever_moving ? 0.0 : last_moving >= end - 0.5 * frame ? -1.0 : last_moving + frame;
    }
};

// Compare frames: [verletbox | Box2D | overlay], each panel width × height under a label bar,
// with a divider between panels. The overlay shows where each engine has a circle: verletbox
// only in orange, Box2D only in blue, both in white (a pixel "has a circle" when it is not the
// background colour).
constexpr int kLabelBar = 24, kDivider = 2;
constexpr std::uint32_t kOnlyVerletbox = 0xff9628, kOnlyBox2d = 0x3c8cff, kBoth = 0xebebeb, kDividerRgb = 0x8c8c8c;

struct Panels {
    int width, height; // one panel, without its label bar
    int frame_width() const { return 3 * width + 2 * kDivider; }
    int frame_height() const { return height + kLabelBar; }
};

std::vector<std::uint8_t> side_by_side(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                       const Panels& p, std::uint32_t background, double t) {
    const int fw = p.frame_width(), fh = p.frame_height();
    std::vector<std::uint8_t> out(static_cast<std::size_t>(fw) * fh * 4, 0);
    auto put = [&](int x, int y, std::uint32_t rgb) {
        std::uint8_t* q = &out[4 * (static_cast<std::size_t>(y) * fw + x)];
        q[0] = (rgb >> 16) & 0xff, q[1] = (rgb >> 8) & 0xff, q[2] = rgb & 0xff, q[3] = 255;
    };
    for (int y = 0; y < fh; ++y)
        for (int x = 0; x < fw; ++x) put(x, y, y < kLabelBar ? 0x000000 : background);
    const std::uint8_t bg[3] = {static_cast<std::uint8_t>(background >> 16), static_cast<std::uint8_t>(background >> 8),
                                static_cast<std::uint8_t>(background)};
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            const std::size_t src = 4 * (static_cast<std::size_t>(y) * p.width + x);
            const std::size_t row = static_cast<std::size_t>(y + kLabelBar) * fw;
            bool in_a = false, in_b = false;
            for (int c = 0; c < 3; ++c) {
                out[4 * (row + x) + c] = a[src + c];
                out[4 * (row + p.width + kDivider + x) + c] = b[src + c];
                in_a |= a[src + c] != bg[c];
                in_b |= b[src + c] != bg[c];
            }
            out[4 * (row + x) + 3] = out[4 * (row + p.width + kDivider + x) + 3] = 255;
            if (in_a || in_b)
                put(2 * (p.width + kDivider) + x, y + kLabelBar,
                    in_a && in_b ? kBoth
                    : in_a       ? kOnlyVerletbox
                                 : kOnlyBox2d);
        }
    for (int y = 0; y < fh; ++y)
        for (int d = 0; d < kDivider; ++d) {
            put(p.width + d, y, kDividerRgb);
            put(2 * p.width + kDivider + d, y, kDividerRgb);
        }
    const std::string time = fmt::format("t = {:.3f} s", t);
    draw_label(out, fw, fh, 6, 5, "verletbox   " + time, 0xffffff);
    draw_label(out, fw, fh, p.width + kDivider + 6, 5, "Box2D 2.4.1   " + time, 0xffffff);
    int x = 2 * (p.width + kDivider) + 6;
    x += draw_label(out, fw, fh, x, 5, "verletbox only ", kOnlyVerletbox);
    x += draw_label(out, fw, fh, x, 5, "Box2D only ", kOnlyBox2d);
    draw_label(out, fw, fh, x, 5, "both", kBoth);
    return out;
}

} // namespace

std::vector<Box2dAdvisory> box2d_advisories(const Scene& s) {
    std::vector<Box2dAdvisory> out;
    const double h = s.frame_interval() / s.box2d.substeps;
    if (const double w = stiffest_omega(s); w > 0.0) {
        const double hw = h * w;
        out.push_back(
            {fmt::format("Box2D: stiffest spring h*omega = {:.3g} at its step h = {:.4g} s (semi-implicit "
                         "Euler is stable below 2){}",
                         hw, h,
                         hw >= 2.0 ? "; its springs are unstable: raise [box2d] substeps to at least " +
                                         std::to_string(static_cast<int>(std::ceil(hw / 1.9 * s.box2d.substeps)))
                                   : ""),
             hw >= 2.0});
    }
    if (const double travel = fastest_travel_per_radius(s); travel > 0.0) {
        // fastest_travel_per_radius is per verletbox step; Box2D's step is h/h_v times longer.
        const double per_step = travel * h / s.h;
        double r_min = 1e300;
        for (const ParticleDef& p : s.particles)
            if (!p.fixed) r_min = std::min(r_min, p.radius);
        const double speed = per_step * r_min / h;
        const Box2dLimits lim = box2d_limits();
        if (speed * h > lim.max_translation)
            out.push_back({fmt::format("Box2D: the fastest circle may reach {:.3g} m/s, {:.3g} m per step, past "
                                       "b2_maxTranslation = {:g} m: Box2D caps it, so it falls slower",
                                       speed, speed * h, lim.max_translation),
                           true});
        if (s.collisions && s.collisions->circles && per_step > 1.0)
            out.push_back({fmt::format("Box2D: a circle may move {:.3g} radius per step; Box2D's continuous collision "
                                       "covers static bodies only, so moving circles can pass through each other",
                                       per_step),
                           true});
    }
    return out;
}

CompareResult compare_scene(const Scene& s, const CompareOptions& o) {
    if (const std::string why = box2d_unsupported(s); !why.empty())
        throw std::invalid_argument(s.source + ": not comparable with Box2D: " + why);
    CompareResult r;
    r.frame_interval = s.frame_interval();
    r.frames = o.frames > 0 ? o.frames : std::max<std::int64_t>(1, std::llround(s.duration / s.frame_interval()));
    World vb(s, o.threads);
    Box2dWorld b2(s);

    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<FrameWriter> writer;
    const RenderDef rd = s.render.value_or(RenderDef{});
    if (!o.out_dir.empty()) {
        renderer = std::make_unique<Renderer>(rd.width, rd.height, s.width, s.height, rd.background, o.gl);
        writer = std::make_unique<FrameWriter>(o.out_dir, Panels{rd.width, rd.height}.frame_width(),
                                               Panels{rd.width, rd.height}.frame_height(), 2);
    }
    const bool speed = s.render && s.render->color == ColorMode::speed;
    auto render = [&](std::int64_t frame) {
        if (!renderer) return;
        std::vector<std::uint8_t> a, b;
        renderer->draw(frame_for_world(s, vb, 1.0 / renderer->scale()));
        renderer->read_rgba(a);
        renderer->draw(frame_for_state(s, b2.positions(), speed ? b2.velocities() : std::span<const double>{},
                                       1.0 / renderer->scale()));
        renderer->read_rgba(b);
        writer->submit(frame, side_by_side(a, b, Panels{rd.width, rd.height}, rd.background,
                                           static_cast<double>(frame) * r.frame_interval));
    };

    Tracker tv, tb;
    const std::size_t n = s.particles.size();
    double ke_v = 0.0, ke_b = 0.0, e_v = 0.0, e_b = 0.0; // summed over the frames of the last second
    std::int64_t ke_frames = 0;
    // Energy: kinetic + gravity + springs (wind and drag have none to count).
    std::vector<double> mass;
    std::vector<std::uint8_t> fixed;
    for (const ParticleDef& p : s.particles) mass.push_back(p.mass), fixed.push_back(p.fixed ? 1 : 0);
    auto energy = [&](std::span<const double> x, double kinetic) {
        return kinetic + potential_energy(s.forces, {x, {}, mass, fixed});
    };
    tv.stats.energy_initial = energy(vb.positions(), vb.kinetic_energy());
    tb.stats.energy_initial = energy(b2.positions(), b2.kinetic_energy());
    const auto started = Clock::now();
    auto shown = started;
    render(0);
    for (std::int64_t f = 1; f <= r.frames; ++f) {
        if (o.progress && Clock::now() - shown > std::chrono::seconds(1)) {
            shown = Clock::now();
            *o.progress << fmt::format("\rcompare: frame {}/{} ({:.0f} s)", f, r.frames,
                                       std::chrono::duration<double>(shown - started).count())
                        << std::flush;
        }
        auto t0 = Clock::now();
        for (int k = 0; k < s.substeps; ++k) vb.step();
        auto t1 = Clock::now();
        b2.step_frame();
        auto t2 = Clock::now();
        tv.stats.wall_seconds += std::chrono::duration<double>(t1 - t0).count();
        tb.stats.wall_seconds += std::chrono::duration<double>(t2 - t1).count();
        const double t = static_cast<double>(f) * r.frame_interval;
        const auto xv = vb.positions(), xb = b2.positions();
        double frame_max = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            frame_max = std::max(frame_max, std::hypot(xv[2 * i] - xb[2 * i], xv[2 * i + 1] - xb[2 * i + 1]));
        r.frame_error.push_back(frame_max);
        r.max_position_error = std::max(r.max_position_error, frame_max);
        tv.observe(s, t, xv, vb.velocities(), vb.overlap_stats());
        tb.observe(s, t, xb, b2.velocities(), b2.overlap_stats());
        if (t >= static_cast<double>(r.frames) * r.frame_interval - kSettleWindow - 0.5 * r.frame_interval) {
            ke_v += vb.kinetic_energy(), ke_b += b2.kinetic_energy();
            e_v += energy(xv, vb.kinetic_energy()), e_b += energy(xb, b2.kinetic_energy());
            ++ke_frames;
        }
        render(f);
    }
    if (o.progress && shown != started) *o.progress << "\n";
    if (writer) writer->finish();
    const auto xv = vb.positions(), xb = b2.positions();
    const double end = static_cast<double>(r.frames) * r.frame_interval;
    tv.finish(s, r.frame_interval, end, xv, vb.kinetic_energy(), vb.overlap_stats());
    tb.finish(s, r.frame_interval, end, xb, b2.kinetic_energy(), b2.overlap_stats());
    tv.stats.energy_final = energy(xv, vb.kinetic_energy());
    tb.stats.energy_final = energy(xb, b2.kinetic_energy());
    const auto moving = static_cast<double>(
        std::count_if(s.particles.begin(), s.particles.end(), [](const ParticleDef& p) { return !p.fixed; }));
    if (ke_frames > 0) {
        tv.stats.energy_last_s_mean = e_v / static_cast<double>(ke_frames);
        tb.stats.energy_last_s_mean = e_b / static_cast<double>(ke_frames);
    }
    if (ke_frames > 0 && moving > 0) {
        tv.stats.kinetic_per_circle_last_s_mean = ke_v / static_cast<double>(ke_frames) / moving;
        tb.stats.kinetic_per_circle_last_s_mean = ke_b / static_cast<double>(ke_frames) / moving;
    }
    r.verletbox = tv.stats;
    r.box2d = tb.stats;
    for (std::size_t i = 0; i < n; ++i) {
        r.final_error.push_back(std::hypot(xv[2 * i] - xb[2 * i], xv[2 * i + 1] - xb[2 * i + 1]));
        r.final_y_verletbox.push_back(xv[2 * i + 1]);
        r.final_y_box2d.push_back(xb[2 * i + 1]);
    }
    return r;
}

std::string compare_table(const Scene& s, const CompareResult& r) {
    const EngineStats &v = r.verletbox, &b = r.box2d;
    const Box2dLimits lim = box2d_limits();
    auto t = [](double x) { return x < 0.0 ? std::string("not within the run") : fmt::format("{:.3f} s", x); };
    std::string out;
    for (const Box2dAdvisory& a : box2d_advisories(s)) out += (a.warning ? "WARNING: " : "") + a.text + "\n";
    if (!out.empty()) out += "\n";
    out += fmt::format("{}: {} frames of {:.4g} s; verletbox {} substeps x {} pass(es), Box2D {} step(s) "
                       "per frame at {}/{} iterations, continuous collision {}\n\n",
                       s.source, r.frames, r.frame_interval, s.substeps, s.collisions ? s.collisions->passes : 0,
                       s.box2d.substeps, s.box2d.velocity_iterations, s.box2d.position_iterations,
                       s.box2d.continuous ? "on" : "off");
    out += "| | verletbox | Box2D 2.4.1 |\n|---|---|---|\n";
    out += fmt::format("| wall time (stepping) | {:.3f} s | {:.3f} s |\n", v.wall_seconds, b.wall_seconds);
    const double frames = static_cast<double>(r.frames);
    out += fmt::format("| ms per frame | {:.3f} | {:.3f} |\n", 1e3 * v.wall_seconds / frames,
                       1e3 * b.wall_seconds / frames);
    out += fmt::format("| mean overlap | {:.3g} m ({:.3g} r) | {:.3g} m ({:.3g} r) |\n", v.overlaps.mean_overlap,
                       v.overlaps.mean_overlap_fraction, b.overlaps.mean_overlap, b.overlaps.mean_overlap_fraction);
    out += fmt::format("| max overlap | {:.3g} m ({:.3g} r) | {:.3g} m ({:.3g} r) |\n", v.overlaps.max_overlap,
                       v.overlaps.max_overlap_fraction, b.overlaps.max_overlap, b.overlaps.max_overlap_fraction);
    out += fmt::format("| contacts | {} | {} |\n", v.overlaps.contacts, b.overlaps.contacts);
    out += fmt::format("| kinetic energy per circle | {:.3g} J | {:.3g} J |\n", v.kinetic_per_circle,
                       b.kinetic_per_circle);
    out += fmt::format("| kinetic energy per circle, mean over the last second | {:.3g} J | {:.3g} J |\n",
                       v.kinetic_per_circle_last_s_mean, b.kinetic_per_circle_last_s_mean);
    // Energy never grows where nothing supplies it (no wind): an engine whose energy, averaged over
    // the last second, is more than 10 % above where it started is off. The mean, not the last
    // frame: a first-order symplectic step (Box2D's) swings the energy by about hω/2 and back.
    const bool supplied = !s.forces.winds.empty();
    auto grew = [&](const EngineStats& e) {
        return !supplied && e.energy_last_s_mean > e.energy_initial + std::max(1e-9, 0.1 * std::abs(e.energy_initial));
    };
    auto energy = [&](const EngineStats& e) {
        return fmt::format("{:.4g} → {:.4g} J{}", e.energy_initial, e.energy_last_s_mean,
                           grew(e) ? " (GREW: this engine's step is off)" : "");
    };
    out += fmt::format("| total energy (kinetic, gravity, springs), start → mean over the last second | {} | {} |\n",
                       energy(v), energy(b));
    out += fmt::format("| centre-of-mass height | {:.4f} m | {:.4f} m |\n", v.com_height, b.com_height);
    out += fmt::format("| first contact | {} | {} |\n", t(v.first_contact), t(b.first_contact));
    out += fmt::format("| settled (rms speed < 1 cm/s from then on) | {} | {} |\n", t(v.settle_time), t(b.settle_time));
    if (s.particles.size() <= 10)
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            out += fmt::format("| circle {}: final y; distance between the engines | {:.4f} m | {:.4f} m; {:.4f} m |\n",
                               i, r.final_y_verletbox[i], r.final_y_box2d[i], r.final_error[i]);
    out += fmt::format("| largest distance between the engines, any frame, any circle | {:.4f} m | |\n",
                       r.max_position_error);
    out += fmt::format(
        "\nBox2D's limits behind differences: it leaves up to b2_linearSlop = {:.3g} m of overlap at "
        "rest, keeps circles {:.3g} m off its edges (b2_polygonRadius), and moves a body at most "
        "b2_maxTranslation = {:.3g} m per step; verletbox's relaxation has no slop or skin. Both engines run "
        "the scene's restitution and friction (circles do not rotate in either).\n",
        lim.linear_slop, lim.edge_skin, lim.max_translation);
    return out;
}

std::string compare_json(const Scene& s, const CompareResult& r) {
    auto side = [](const EngineStats& e) {
        return fmt::format("{{\"wall_time_s\": {}, \"mean_overlap\": {}, \"max_overlap\": {}, \"contacts\": {}, "
                           "\"kinetic_energy_per_circle\": {}, \"kinetic_energy_per_circle_last_s_mean\": {}, "
                           "\"com_height\": {}, \"first_contact_s\": {}, \"settle_time_s\": {}, "
                           "\"energy_initial\": {}, \"energy_final\": {}, \"energy_last_s_mean\": {}}}",
                           e.wall_seconds, e.overlaps.mean_overlap, e.overlaps.max_overlap, e.overlaps.contacts,
                           e.kinetic_per_circle, e.kinetic_per_circle_last_s_mean, e.com_height, e.first_contact,
                           e.settle_time, e.energy_initial, e.energy_final, e.energy_last_s_mean);
    };
    return fmt::format("{{\n  \"scene\": \"{}\",\n  \"frames\": {},\n  \"verletbox\": {},\n  \"box2d\": {},\n"
                       "  \"max_position_error\": {},\n  \"final_error\": [{}],\n  \"frame_error\": [{}]\n}}\n",
                       s.source, r.frames, side(r.verletbox), side(r.box2d), r.max_position_error,
                       fmt::join(r.final_error, ", "), fmt::join(r.frame_error, ", "));
}

} // namespace vbx
