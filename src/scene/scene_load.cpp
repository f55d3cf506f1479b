#include <verletbox/scene_load.h>

#include "constants.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include <verletbox/errors.h>

#include "rng.h"
#include "scene_fields.h"
#include "scene_text.h"

namespace vbx {

namespace {

// Physical sanity bounds: beyond these a value is a typo, not a scene.
constexpr Range kCoordinate{-1e9, 1e9};     // m
constexpr Range kSpeed{-1e8, 1e8};          // m/s
constexpr Range kMass{0.0, 1e9, true};      // kg
constexpr Range kRadius{0.0, 1e6, true};    // m
constexpr Range kWorldSize{0.0, 1e6, true}; // m
constexpr Range kStiffness{0.0, 1e12};      // N/m, N·s/m
constexpr Range kLength{0.0, 1e6};          // m

// --- particles ------------------------------------------------------------------------------

// Properties every particle block shares.
ParticleDef read_common(Fields& f) {
    ParticleDef p;
    p.velocity = f.vec2("vel", Vec2{}, kSpeed);
    p.mass = f.number("mass", 1.0, kMass);
    p.radius = f.number("radius", 0.1, kRadius);
    p.group = static_cast<std::uint32_t>(f.integer("group", 0, 0, 1'000'000));
    p.fixed = f.boolean("static", false);
    p.restitution = f.number("restitution", 0.0, Range{0.0, 1.0});
    p.friction = f.number("friction", 0.0, Range{0.0, 100.0});
    if (p.fixed) p.velocity = {};
    return p;
}

// How many particles a block makes, and (for a grid) how many per row.
struct BlockShape {
    std::int64_t count = 1, per_row = 1;
};

BlockShape block_shape(Fields& f, const std::string& kind) {
    if (kind == "single") return {};
    if (kind == "grid") {
        auto [nx, ny] = f.int_pair("count", 1, kMaxParticles);
        if (nx * ny > kMaxParticles)
            f.fail("count", fmt::format("{} x {} particles is more than the limit of {}", nx, ny, kMaxParticles));
        return {nx * ny, nx};
    }
    const std::int64_t n = f.integer("count", std::nullopt, kind == "line" ? 2 : 1, kMaxParticles);
    return {n, n};
}

void read_particles(Fields& top, Scene& s) {
    std::int64_t total = 0;
    for (Fields& f : top.tables("particles")) {
        const std::string kind = f.choice("kind", "single", {"single", "grid", "random", "line"});
        const BlockShape shape = block_shape(f, kind);
        const std::int64_t count = shape.count;
        total += count;
        if (total > kMaxParticles)
            f.fail("count", fmt::format("the scene would hold {} particles; the limit is {}", total, kMaxParticles));
        const ParticleDef base = read_common(f);
        auto emit = [&](Vec2 pos) {
            ParticleDef p = base;
            p.position = pos;
            s.particles.push_back(p);
        };
        if (kind == "single") {
            emit(f.vec2("pos", std::nullopt, kCoordinate));
        } else if (kind == "grid") {
            // Centres origin + (i·dx, j·dy), i fastest: ids run along rows; `jitter` moves each
            // by a seeded uniform offset in [-jitter, jitter]² (a perfect lattice stacks in columns).
            const Vec2 origin = f.vec2("origin", std::nullopt, kCoordinate);
            const Vec2 spacing = f.vec2("spacing", std::nullopt, Range{0.0, 1e6, true});
            const double jitter = f.number("jitter", 0.0, Range{0.0, 1e6});
            Rng rng(static_cast<std::uint64_t>(f.integer("seed", 1, 0, INT64_MAX)));
            const std::int64_t nx = shape.per_row;
            for (std::int64_t k = 0; k < count; ++k) {
                const double jx = jitter > 0.0 ? rng.uniform(-jitter, jitter) : 0.0;
                const double jy = jitter > 0.0 ? rng.uniform(-jitter, jitter) : 0.0;
                emit({origin.x + static_cast<double>(k % nx) * spacing.x + jx,
                      origin.y + static_cast<double>(k / nx) * spacing.y + jy});
            }
        } else if (kind == "line") {
            // count centres evenly from `from` to `to`, both ends included.
            const Vec2 a = f.vec2("from", std::nullopt, kCoordinate), b = f.vec2("to", std::nullopt, kCoordinate);
            for (std::int64_t k = 0; k < count; ++k) {
                const double u = static_cast<double>(k) / static_cast<double>(count - 1);
                emit(a + u * (b - a));
            }
        } else { // random: uniform in the box [min, max], from our own seeded generator
            const Vec2 lo = f.vec2("min", std::nullopt, kCoordinate), hi = f.vec2("max", std::nullopt, kCoordinate);
            if (!(hi.x >= lo.x && hi.y >= lo.y)) f.fail("max", "must be >= min in both components");
            Rng rng(static_cast<std::uint64_t>(f.integer("seed", 1, 0, INT64_MAX)));
            for (std::int64_t k = 0; k < count; ++k) {
                const double x = rng.uniform(lo.x, hi.x);
                const double y = rng.uniform(lo.y, hi.y);
                emit({x, y});
            }
        }
        f.finish();
    }
}

// --- forces ---------------------------------------------------------------------------------

std::uint32_t particle_id(Fields& f, std::string_view key, const Scene& s) {
    const auto n = static_cast<std::int64_t>(s.particles.size());
    if (n == 0) f.fail(key, "the scene has no particles to attach to");
    return static_cast<std::uint32_t>(f.integer(key, std::nullopt, 0, n - 1));
}

double initial_distance(const Scene& s, std::uint32_t a, std::uint32_t b) {
    return length(s.particles[a].position - s.particles[b].position);
}

void read_forces(Fields& top, Scene& s) {
    auto forces = top.table("forces");
    if (!forces) return;
    ForceSet& fs = s.forces;
    if (auto g = forces->table("gravity")) {
        fs.gravity = g->vec2("g", Vec2{0.0, -9.81}, Range{-1e6, 1e6});
        g->finish();
    }
    for (Fields& w : forces->tables("wind")) {
        Wind wind;
        wind.field = w.choice_of("field", WindField::uniform);
        wind.velocity = w.vec2("velocity", std::nullopt, kSpeed);
        wind.c = w.number("c", 1.0, kStiffness);
        if (wind.field == WindField::gust) {
            wind.amplitude = w.number("amplitude", 0.5, Range{0.0, 1e3});
            wind.frequency = w.number("frequency", std::nullopt, Range{0.0, 1e6});
        }
        if (wind.field == WindField::shear) wind.scale = w.number("scale", s.height, kWorldSize);
        s.forces.winds.push_back(wind);
        w.finish();
    }
    if (auto d = forces->table("drag")) {
        fs.drag = Drag{d->number("k", std::nullopt, kStiffness), d->number("n", 2.0, Range{0.0, 10.0})};
        d->finish();
    }
    if (auto v = forces->table("viscosity")) {
        fs.viscosity = v->number("c", std::nullopt, kStiffness);
        v->finish();
    }
    for (Fields& a : forces->tables("anchor")) {
        AnchorSpring sp;
        sp.particle = particle_id(a, "particle", s);
        sp.anchor = a.vec2("anchor", std::nullopt, kCoordinate);
        sp.ks = a.number("ks", std::nullopt, kStiffness);
        sp.kd = a.number("kd", 0.0, kStiffness);
        sp.rest = a.number("rest", length(s.particles[sp.particle].position - sp.anchor), kLength);
        fs.anchors.push_back(sp);
        a.finish();
    }
    for (Fields& f : forces->tables("spring")) {
        Spring sp;
        sp.a = particle_id(f, "a", s);
        sp.b = particle_id(f, "b", s);
        if (sp.a == sp.b) f.fail("b", "a spring needs two different particles");
        sp.ks = f.number("ks", std::nullopt, kStiffness);
        sp.kd = f.number("kd", 0.0, kStiffness);
        sp.rest = f.number("rest", initial_distance(s, sp.a, sp.b), kLength);
        fs.springs.push_back(sp);
        f.finish();
    }
    for (Fields& f : forces->tables("chain")) { // springs first–first+1, …, last-1–last
        const std::uint32_t first = particle_id(f, "first", s), last = particle_id(f, "last", s);
        if (last <= first) f.fail("last", "must be greater than first");
        const double ks = f.number("ks", std::nullopt, kStiffness);
        const double kd = f.number("kd", 0.0, kStiffness);
        const std::optional<double> rest = f.optional_number("rest", kLength);
        for (std::uint32_t i = first; i < last; ++i)
            fs.springs.push_back({i, i + 1, ks, rest ? *rest : initial_distance(s, i, i + 1), kd});
        f.finish();
    }
    forces->finish();
}

// --- the rest -------------------------------------------------------------------------------

void read_time(Fields& top, Scene& s) {
    auto t = top.table("time");
    if (!t) top.fail_table("missing required table [time] (h or fps, and duration)");
    // Collisions want several short steps per frame (substeps beat passes): 8 by default.
    s.substeps = static_cast<int>(t->integer("substeps", top.has("collisions") ? 8 : 1, 1, 10'000));
    const auto h = t->optional_number("h", Range{0.0, 10.0, true});
    const auto fps = t->optional_number("fps", Range{0.0, 1e6, true});
    if (h && fps) t->fail("fps", "give either h or fps, not both");
    if (!h && !fps) t->fail_table("missing required key 'h' (or 'fps')");
    s.h = h ? *h : 1.0 / (*fps * s.substeps);
    s.duration = t->number("duration", std::nullopt, Range{0.0, 1e9, true});
    if (s.duration / s.h > static_cast<double>(kMaxSteps))
        t->fail("duration", fmt::format("{:g} s at h = {:g} s is {:.3g} steps; the limit is {:.0e}", s.duration, s.h,
                                        s.duration / s.h, static_cast<double>(kMaxSteps)));
    if (s.steps() < 1) t->fail("duration", "is shorter than half a step");
    t->finish();
}

void read_integrator(Fields& top, Scene& s) {
    IntegratorSettings& in = s.integrator;
    auto f = top.table("integrator");
    if (!f) return;
    std::vector<std::string_view> names;
    for (Method m : all_methods()) names.push_back(method_name(m));
    in.method = *method_from_name(f->choice("method", "verlet", names));
    in.start = f->choice_of("start", VerletStart::second_order);
    const auto delta = f->optional_number("delta", Range{0.0, 1.0});
    const auto gamma = f->optional_number("gamma", kNonNegative);
    if ((delta || gamma) && in.method != Method::verlet_viscous)
        f->fail(delta ? "delta" : "gamma", "applies to method 'verlet-viscous' only");
    if (delta && gamma) f->fail("gamma", "give either delta (per step) or gamma (1/s, δ = γh), not both");
    if (in.method == Method::verlet_viscous) {
        // δ = γ h keeps the drag rate γ fixed when h changes; a fixed δ would not.
        in.delta = gamma ? *gamma * s.h : delta.value_or(0.01);
        if (in.delta > 1.0)
            f->fail("gamma", fmt::format("γh = {:g} exceeds 1: the step is too long for this drag", in.delta));
    }
    f->finish();
}

void check_integrator_fits_forces(Fields& top, Scene& s) {
    s.integrator.velocity_forces = s.forces.needs_velocity();
    if (!s.integrator.velocity_forces || accepts_velocity_forces(s.integrator.method)) return;
    auto f = top.table("integrator");
    const std::string what =
        fmt::format("'{}' has no velocity to give the declared velocity-dependent forces (drag, viscosity or a spring "
                    "with kd > 0); use 'verlet-pc' (second order) or 'verlet-backward', or for pure viscosity "
                    "'verlet-viscous' with gamma = c/m",
                    method_name(s.integrator.method));
    if (f) f->fail("method", what);
    top.fail_table(what);
}

void read_pendulum(Fields& top, Scene& s) {
    auto f = top.table("pendulum");
    if (!f) return;
    PendulumDef p;
    p.length = f->number("length", std::nullopt, Range{0.0, 1e6, true});
    p.g = f->number("g", 9.81, Range{0.0, 1e6, true});
    const auto deg = f->optional_number("theta0_deg", Range{-180.0, 180.0});
    const auto rad = f->optional_number("theta0", Range{-std::numbers::pi, std::numbers::pi});
    if (deg && rad) f->fail("theta0", "give either theta0 (rad) or theta0_deg, not both");
    p.theta0 = rad ? *rad : deg.value_or(0.0) * std::numbers::pi / 180.0;
    if (std::abs(p.theta0) >= std::numbers::pi)
        f->fail(rad ? "theta0" : "theta0_deg", "the inverted pendulum (180°) never swings: its period is infinite");
    p.omega0 = f->number("omega0", 0.0, Range{-1e6, 1e6});
    p.pivot = f->vec2("pivot", Vec2{0.5 * s.width, 0.5 * s.height}, kCoordinate);
    p.bob_radius = f->number("bob_radius", 0.05 * p.length, kRadius);
    f->finish();
    if (!s.particles.empty() || !s.forces.empty())
        f->fail_table("a pendulum scene is a 1-DOF angle system: declare no [[particles]] or [forces] beside it");
    s.pendulum = p;
}

std::uint32_t parse_colour(Fields& f, std::string_view key, std::uint32_t fallback) {
    if (!f.has(key)) return fallback;
    const std::string c = f.string(key, std::nullopt);
    if (c.size() != 7 || c[0] != '#' || c.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
        f.fail(key, fmt::format("'{}' is not a colour of the form \"#rrggbb\"", c));
    return static_cast<std::uint32_t>(std::stoul(c.substr(1), nullptr, 16));
}

void read_render(Fields& top, Scene& s) {
    auto f = top.table("render");
    if (!f) return;
    RenderDef r;
    r.width = static_cast<int>(f->integer("width", 800, 16, 16384));
    r.height = static_cast<int>(f->integer("height", 800, 16, 16384));
    r.background = parse_colour(*f, "background", r.background);
    r.color = f->choice_of("color", ColorMode::particle);
    f->finish();
    s.render = r;
}

void read_collisions(Fields& top, Scene& s) {
    auto f = top.table("collisions");
    if (!f) return;
    CollisionDef c;
    c.passes = static_cast<int>(f->integer("passes", 1, 1, 1000));
    c.velocity_sweeps = static_cast<int>(f->integer("velocity_sweeps", c.velocity_sweeps, 1, 1000));
    c.mode = f->choice_of("mode", RelaxMode::gauss_seidel);
    c.split = f->choice_of("split", MassSplit::mass);
    c.response = f->choice_of("response", ContactResponse::velocity);
    c.restitution_threshold = f->number("restitution_threshold", c.restitution_threshold, Range{0.0, 1e6});
    c.wall_restitution = f->number("wall_restitution", 0.0, Range{0.0, 1.0});
    c.wall_friction = f->number("wall_friction", 0.0, Range{0.0, 100.0});
    c.broad_phase = f->choice_of("broad_phase", BroadPhase::grid);
    c.circles = f->boolean("circles", true);
    c.window = f->boolean("window", true);
    c.warm_start = f->boolean("warm_start", false);
    if (c.warm_start && (c.mode != RelaxMode::gauss_seidel || c.broad_phase != BroadPhase::grid ||
                         c.response != ContactResponse::velocity))
        f->fail("warm_start", "the impulse pass warm-starts the contacts the Gauss-Seidel pass lists on the grid: it "
                              "needs mode = \"gauss-seidel\", broad_phase = \"grid\" and response = \"velocity\"");
    if (c.broad_phase == BroadPhase::all_pairs && s.particles.size() > kAllPairsLimit)
        f->fail("broad_phase",
                fmt::format("all-pairs is O(N^2), the test oracle: at most {} circles (the scene has {})",
                            kAllPairsLimit, s.particles.size()));
    if (s.integrator.method == Method::staggered)
        f->fail_table("'staggered' keeps two interleaved half-step states that relaxation cannot move "
                      "consistently; use a Verlet-family method (positions carry the velocity)");
    if (s.pendulum) f->fail_table("a pendulum scene has no circles to collide");
    f->finish();
    s.collisions = c;
}

void read_box2d(Fields& top, Scene& s) {
    auto f = top.table("box2d");
    if (!f) return;
    s.box2d.velocity_iterations = static_cast<int>(f->integer("velocity_iterations", 8, 1, 1000));
    s.box2d.position_iterations = static_cast<int>(f->integer("position_iterations", 3, 1, 1000));
    s.box2d.substeps = static_cast<int>(f->integer("substeps", 1, 1, 1000));
    s.box2d.continuous = f->boolean("continuous", true);
    f->finish();
}

// An [output] path: relative to the scene file's folder, and inside it (no absolute path, no
// ".."), so a scene cannot name a file elsewhere on the user's machine.
std::string output_path(Fields& f, std::string_view key, const std::string& scene_name) {
    const std::string given = f.string(key, "");
    if (given.empty()) return given;
    const std::filesystem::path p(given);
    if (p.is_absolute()) f.fail(key, fmt::format("'{}' is absolute; [output] paths are relative to the scene", given));
    for (const auto& part : p)
        if (part == "..") f.fail(key, fmt::format("'{}' leaves the scene's folder ('..')", given));
    return (std::filesystem::path(scene_name).parent_path() / p).lexically_normal().string();
}

void read_output(Fields& top, Scene& s) {
    auto f = top.table("output");
    if (!f) return;
    s.output.state_csv = output_path(*f, "state_csv", s.source);
    s.output.summary_json = output_path(*f, "summary_json", s.source);
    f->finish();
}

Scene read_scene(const toml::table& root, const std::string& name) {
    Scene s;
    s.source = name;
    Fields top(root, "", name);
    top.string("name", ""); // free text, for people
    top.string("description", "");
    if (auto w = top.table("world")) {
        s.width = w->number("width", 10.0, kWorldSize);
        s.height = w->number("height", 10.0, kWorldSize);
        w->finish();
    }
    read_time(top, s);
    read_integrator(top, s);
    read_particles(top, s);
    read_forces(top, s);
    read_pendulum(top, s);
    read_collisions(top, s);
    read_render(top, s);
    read_output(top, s);
    read_box2d(top, s);
    if (s.particles.empty() && !s.pendulum) top.fail_table("the scene declares no [[particles]] and no [pendulum]");
    check_integrator_fits_forces(top, s);
    top.finish();
    return s;
}

} // namespace

std::int64_t Scene::steps() const { return std::llround(duration / h); }

Scene load_scene_string(std::string_view text, const std::string& name) {
    guard_toml_text(text, name);
    try {
        const toml::table root = toml::parse(text, name);
        return read_scene(root, name);
    } catch (const toml::parse_error& e) {
        const auto& src = e.source();
        throw SceneError(name, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), "(syntax)",
                         std::string(e.description()));
    }
}

std::int64_t steps_for_time(const Scene& s, double seconds, const std::string& flag, bool positive) {
    if (!std::isfinite(seconds) || seconds < 0.0 || (positive && seconds == 0.0) || seconds > 1e9)
        throw UsageError(
            fmt::format("{} {}: must be a finite number of seconds in {}0, 1e9]", flag, seconds, positive ? "(" : "["));
    if (seconds / s.h > static_cast<double>(kMaxSteps))
        throw UsageError(fmt::format("{} {}: {:.3g} steps at h = {:g} s; the limit is {:.0e}", flag, seconds,
                                     seconds / s.h, s.h, static_cast<double>(kMaxSteps)));
    return std::llround(seconds / s.h);
}

Scene load_scene_file(const std::string& path) { return load_scene_string(read_scene_text(path), path); }

} // namespace vbx
