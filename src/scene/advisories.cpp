#include "advisories.h"

#include "constants.h"
#include "relax.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace vbx {

double stiffest_omega(const Scene& s) {
    // Row sums of |M⁻¹K| for the linearised springs: a particle's own springs on the diagonal,
    // the same stiffness again off the diagonal for each moving partner.
    const std::size_t n = s.particles.size();
    std::vector<double> row(n, 0.0);
    for (const AnchorSpring& a : s.forces.anchors) row[a.particle] += a.ks;
    for (const Spring& sp : s.forces.springs) {
        const bool a_moves = !s.particles[sp.a].fixed, b_moves = !s.particles[sp.b].fixed;
        row[sp.a] += sp.ks * (b_moves ? 2.0 : 1.0);
        row[sp.b] += sp.ks * (a_moves ? 2.0 : 1.0);
    }
    double w2 = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (!s.particles[i].fixed) w2 = std::max(w2, row[i] / s.particles[i].mass);
    return std::sqrt(w2);
}

double fastest_travel_per_radius(const Scene& s) {
    const double g = s.forces.gravity ? length(*s.forces.gravity) : 0.0;
    double worst = 0.0;
    for (const ParticleDef& p : s.particles) {
        if (p.fixed) continue;
        const double v = std::sqrt(dot(p.velocity, p.velocity) + 2.0 * g * s.height);
        worst = std::max(worst, v * s.h / p.radius);
    }
    return worst;
}

namespace {
// The files `run` writes when no flag overrides them ([output], resolved against the scene).
void add_outputs(const Scene& s, std::vector<std::string>& out) {
    if (!s.output.state_csv.empty()) out.push_back("output: state CSV -> " + s.output.state_csv);
    if (!s.output.summary_json.empty()) out.push_back("output: summary JSON -> " + s.output.summary_json);
}
} // namespace

std::vector<std::string> describe(const Scene& s) {
    std::vector<std::string> out;
    const IntegratorSettings& in = s.integrator;
    std::string method = fmt::format("integrator: {}", method_name(in.method));
    if (method_info(in.method).verlet_family) method += fmt::format(" (start: {})", verlet_start_name(in.start));
    if (in.method == Method::verlet_viscous)
        method += fmt::format(", delta = {:g} (gamma = {:g}/s)", in.delta, in.delta / s.h);
    out.push_back(method);
    out.push_back(fmt::format("time: h = {:g} s, {} steps to {:g} s, {} substep(s) per frame ({:g} frames/s)", s.h,
                              s.steps(), s.duration, s.substeps, 1.0 / s.frame_interval()));
    if (s.pendulum) {
        const PendulumDef& p = *s.pendulum;
        out.push_back(fmt::format("pendulum: 1-DOF angle system, l = {:g} m, g = {:g} m/s^2, theta0 = {:g} deg, "
                                  "w0 = {:g} rad/s",
                                  p.length, p.g, p.theta0 * 180.0 / std::numbers::pi, p.omega0));
        out.push_back("velocity needed by forces: no");
        add_outputs(s, out);
        return out;
    }
    const auto statics = std::count_if(s.particles.begin(), s.particles.end(), [](auto& p) { return p.fixed; });
    out.push_back(
        fmt::format("world: {:g} x {:g} m; particles: {} ({} static)", s.width, s.height, s.particles.size(), statics));
    const ForceSet& f = s.forces;
    std::vector<std::string> names;
    for (const ForceKind& k : force_kinds())
        if (k.count(f) > 0) names.push_back(k.describe(f));
    out.push_back("forces: " + (names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
    out.push_back(fmt::format("velocity needed by forces: {}", f.needs_velocity() ? "yes" : "no"));
    if (const auto& c = s.collisions) {
        out.push_back(fmt::format("collisions: {} {} pass(es) per step, {} split, {} broad phase{}{}", c->passes,
                                  name_of(c->mode), name_of(c->split), name_of(c->broad_phase),
                                  c->circles ? "" : ", circles off", c->window ? ", window clamp" : ""));
        double e_lo = 1.0, e_hi = 0.0, mu_lo = 1e300, mu_hi = 0.0;
        for (const ParticleDef& p : s.particles) {
            e_lo = std::min(e_lo, p.restitution), e_hi = std::max(e_hi, p.restitution);
            mu_lo = std::min(mu_lo, p.friction), mu_hi = std::max(mu_hi, p.friction);
        }
        auto span = [](double lo, double hi) {
            return lo == hi ? fmt::format("{:g}", lo) : fmt::format("{:g}-{:g}", lo, hi);
        };
        if (c->response == ContactResponse::positions)
            out.push_back("contacts: response positions (the slides: a push becomes speed; restitution and friction "
                          "are not used)");
        else
            out.push_back(fmt::format(
                "contacts: response velocity; restitution {} (walls {:g}, below {:g} m/s none), "
                "friction {} (walls {:g}); each contact, with a circle or a wall, takes the "
                "max e and the geometric mean of mu of its two sides{}{}",
                span(e_lo, e_hi), c->wall_restitution, c->restitution_threshold, span(mu_lo, mu_hi), c->wall_friction,
                c->warm_start ? "; warm-started impulses before the position passes" : "",
                fmt::format("; {} velocity sweep{} a step", c->velocity_sweeps, c->velocity_sweeps == 1 ? "" : "s")));
    } else {
        out.push_back("collisions: none");
    }
    add_outputs(s, out);
    return out;
}

InitialOverlaps initial_overlaps(const Scene& s) {
    // A uniform grid of cells one largest diameter wide: circles sorted by cell, each tested
    // against the circles of its own cell and of the 4 cells after it (each pair once). Pair
    // tests stop at kMaxOverlapTests, so a scene of a million coincident circles costs seconds,
    // not hours; the count is then a lower bound.
    const std::size_t n = s.particles.size();
    double cell = 0.0;
    for (const ParticleDef& p : s.particles) cell = std::max(cell, 2.0 * p.radius);
    InitialOverlaps o;
    if (n < 2 || !(cell > 0.0)) return o;
    struct Key {
        std::int64_t cx, cy;
        std::uint32_t id;
        bool operator<(const Key& k) const { return cx != k.cx ? cx < k.cx : cy != k.cy ? cy < k.cy : id < k.id; }
    };
    // Cell coordinates clamped well inside int64 (a 1e-12 m circle at 1e9 m is cell 5e20): the
    // cast is then defined, and far cells still never touch.
    auto cell_of = [cell](double v) {
        return static_cast<std::int64_t>(std::clamp(std::floor(v / cell), -4e18, 4e18));
    };
    std::vector<Key> keys(n);
    for (std::uint32_t i = 0; i < n; ++i)
        keys[i] = {cell_of(s.particles[i].position.x), cell_of(s.particles[i].position.y), i};
    std::sort(keys.begin(), keys.end());
    std::size_t tests = 0;
    auto test = [&](std::uint32_t i, std::uint32_t j) {
        const ParticleDef &p = s.particles[i], &q = s.particles[j];
        if (p.fixed && q.fixed) return;
        ++tests;
        const double dx = q.position.x - p.position.x, dy = q.position.y - p.position.y, r = p.radius + q.radius;
        if (dx * dx + dy * dy >= r * r) return;
        const double depth = r - std::sqrt(dx * dx + dy * dy);
        // Circles placed exactly touching (a packed lattice) overlap by rounding, ~1e-16 r:
        // below 1e-9 of the radii they count as touching.
        if (depth <= 1e-9 * r) return;
        ++o.pairs;
        if (depth > o.worst) {
            o.worst = depth;
            o.worst_fraction = depth / std::min(p.radius, q.radius);
            o.a = std::min(i, j), o.b = std::max(i, j);
        }
    };
    const std::pair<int, int> forward[] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    for (std::size_t k = 0; k < n && tests < kMaxOverlapTests; ++k) {
        const Key& me = keys[k];
        for (std::size_t l = k + 1; l < n && keys[l].cx == me.cx && keys[l].cy == me.cy; ++l) test(me.id, keys[l].id);
        for (auto [dx, dy] : forward) {
            const Key lo{me.cx + dx, me.cy + dy, 0};
            for (auto it = std::lower_bound(keys.begin(), keys.end(), lo);
                 it != keys.end() && it->cx == lo.cx && it->cy == lo.cy; ++it)
                test(me.id, it->id);
        }
    }
    o.complete = tests < kMaxOverlapTests;
    return o;
}

std::vector<Advisory> advisories(const Scene& s) {
    std::vector<Advisory> out;
    // The equal split moves both circles of a pair by half the overlap whatever their masses:
    // a contact between masses m₁ < m₂ changes the pair's momentum by (m₂ − m₁)/(m₁ + m₂) of
    // the momentum it exchanges.
    if (s.collisions && s.collisions->split == MassSplit::equal) {
        double lo = 1e300, hi = 0.0;
        for (const ParticleDef& p : s.particles)
            if (!p.fixed) lo = std::min(lo, p.mass), hi = std::max(hi, p.mass);
        if (hi > lo)
            out.push_back(
                {fmt::format("collisions: split = \"equal\" with masses from {:g} to {:g} kg: a contact between "
                             "the lightest and the heaviest changes momentum by {:.0f} % of what it exchanges; "
                             "use split = \"mass\"",
                             lo, hi, 100.0 * (hi - lo) / (hi + lo)),
                 true});
    }
    const Method m = s.integrator.method;
    const double limit = stability_limit(m);
    auto oscillator = [&](const char* what, double omega) {
        const double hw = s.h * omega;
        if (m == Method::euler) {
            // Euler multiplies an undamped oscillator's energy by (1 + h²ω²) every step.
            const double growth = std::pow(1.0 + hw * hw, static_cast<double>(s.steps()));
            out.push_back({fmt::format("{}: h*omega = {:.4g}; euler has no stable step for oscillation: energy grows "
                                       "by (1 + h^2 omega^2) per step, x{:.3g} over the run",
                                       what, hw, growth),
                           growth > 1.1});
        } else {
            out.push_back(
                {fmt::format("{}: h*omega = {:.4g} (stable below {:.4g} for {})", what, hw, limit, method_name(m)),
                 hw >= limit});
        }
    };
    if (s.pendulum) {
        oscillator("pendulum (small-angle)", std::sqrt(s.pendulum->g / s.pendulum->length));
        return out;
    }
    if (const double w = stiffest_omega(s); w > 0.0) oscillator("stiffest spring", w);
    const bool colliding = s.collisions && s.collisions->circles;
    if (const double travel = fastest_travel_per_radius(s); travel > 0.0) {
        // A circle that moves more than its radius per step can pass through another one
        // between two steps (relaxation only sees overlaps at the end of a step).
        if (colliding)
            out.push_back({fmt::format("fastest circle: up to {:.3g} radius per step (sqrt(v0^2 + 2|g|H) h / r); "
                                       "above 1 a circle can tunnel through others",
                                       travel),
                           travel > 1.0});
        else
            out.push_back({fmt::format("fastest circle: up to {:.3g} radius per step; no circle collisions are "
                                       "declared, so nothing can tunnel",
                                       travel),
                           false});
    }
    if (s.collisions && s.collisions->window)
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            const ParticleDef& p = s.particles[i];
            if (!p.fixed && (2.0 * p.radius > s.width || 2.0 * p.radius > s.height)) {
                out.push_back({fmt::format("particle {} (r = {:g} m) is wider than the window: the clamp holds its "
                                           "centre at the middle of the window in that direction",
                                           i, p.radius),
                               true});
                break;
            }
        }
    if (s.collisions && s.collisions->circles && !s.particles.empty()) {
        // Σπr² against the window: above the densest packing of equal circles (hexagonal,
        // π/(2√3) = 0.9069) the circles cannot all fit without overlapping.
        double area = 0.0;
        for (const ParticleDef& p : s.particles) area += std::numbers::pi * p.radius * p.radius;
        const double fill = area / (s.width * s.height);
        if (fill > kHexagonalPacking)
            out.push_back({fmt::format("packing: the circles cover {:.0f} % of the window, more than the densest "
                                       "packing of equal circles ({:.1f} %): they cannot fit without overlapping{}",
                                       100.0 * fill, 100.0 * kHexagonalPacking,
                                       fill > 1.0 ? " (more circle than window: relaxation cannot separate them)" : ""),
                           true});
        else
            out.push_back({fmt::format("packing: the circles cover {:.1f} % of the window (densest packing of equal "
                                       "circles: {:.1f} %)",
                                       100.0 * fill, 100.0 * kHexagonalPacking),
                           false});
        const InitialOverlaps o = initial_overlaps(s);
        if (o.pairs > 0) {
            const bool velocity = s.collisions->response == ContactResponse::velocity;
            std::vector<double> radius;
            std::vector<std::uint8_t> fixed;
            for (const ParticleDef& p : s.particles) radius.push_back(p.radius), fixed.push_back(p.fixed ? 1 : 0);
            // The solver's own test (relax.h): such circles get kMaxJammedSeparationPasses.
            const bool jammed = s.collisions->window && moving_circles_cannot_fit(radius, fixed, s.width, s.height);
            out.push_back(
                {fmt::format(
                     "overlaps at t = 0: {}{} pair(s), the worst particles {} and {} by {:.3g} m ({:.0f} % of the "
                     "smaller radius); {}",
                     o.complete ? "" : "at least ", o.pairs, o.a, o.b, o.worst, 100.0 * o.worst_fraction,
                     velocity ? "they are pushed apart before the first step as positions only, at no speed" +
                                    (jammed ? fmt::format(", for at most {} passes, as they cannot all fit",
                                                          kMaxJammedSeparationPasses)
                                            : std::string())
                              : std::string("response = \"positions\" turns each push into outward speed (energy)")),
                 true});
        }
    }
    // Linear drag c/m acts like y' = -(c/m) y: explicit steps need h c/m < 2.
    if (s.forces.viscosity) {
        double worst = 0.0;
        for (const ParticleDef& p : s.particles)
            if (!p.fixed) worst = std::max(worst, s.h * *s.forces.viscosity / p.mass);
        out.push_back({fmt::format("viscosity: h*c/m = {:.3g} (explicit steps need < 2)", worst), worst >= 2.0});
    }
    return out;
}

} // namespace vbx
