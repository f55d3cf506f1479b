#include "solver.h"

#include <atomic>
#include <cmath>
#include <type_traits>

#include <fmt/format.h>

#include <verletbox/errors.h>

#include "constants.h"
#include "hash.h"
#include "kernels.h"

namespace vbx {

namespace {
// NaN, infinite, or past kRunawayCoordinate: the state of a run that has blown up.
inline bool is_runaway(double q) { return !(std::abs(q) < kRunawayCoordinate); }
} // namespace

// Split [0, n) into contiguous chunks for the pool, one a thread, sized by the threads' speeds
// at this stage (ThreadPool::run_split); each index is handled by exactly one task, so results
// depend neither on the count nor on the split. Each chunk runs on the active kernels (kernels.h).
template <class Fn>
void Solver::parallel_chunks(std::size_t n, Fn&& fn) {
    const std::size_t tasks = std::min<std::size_t>(pool_->threads(), std::max<std::size_t>(1, n / kChunkGrain));
    static const char site = 0; // one a stage: each lambda type is its own instance
    pool_->run_split(&site, n, tasks,
                     [&](std::size_t, std::size_t begin, std::size_t end) { with_kernels([&] { fn(begin, end); }); });
}

Solver::Solver(const WorldDef& def, unsigned threads, std::optional<std::uint64_t> renumber_sorts,
               const SeparationProgress& progress)
    : renumber_sorts_(renumber_sorts.value_or(def.particles.size() >= kRenumberCircles ? kRenumberSorts : 0)),
      settings_(def.integrator), h_(def.h), forces_(def.forces), state_(2 * def.particles.size()),
      collisions_(def.collisions), width_(def.width), height_(def.height),
      pool_(std::make_unique<ThreadPool>(std::max(1u, threads))) {
    settings_.velocity_forces = settings_.velocity_forces || forces_.needs_velocity();
    constant_forces_ = forces_.constant();
    const std::size_t n = def.particles.size();
    mass_.reserve(n);
    inv_mass_.reserve(n);
    radius_.reserve(n);
    fixed_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleDef& p = def.particles[i];
        state_.x[2 * i] = p.position.x;
        state_.x[2 * i + 1] = p.position.y;
        state_.v[2 * i] = p.velocity.x;
        state_.v[2 * i + 1] = p.velocity.y;
        mass_.push_back(p.mass);
        inv_mass_.push_back(p.fixed ? 0.0 : 1.0 / p.mass); // static circles: infinite mass
        radius_.push_back(p.radius);
        fixed_.push_back(p.fixed ? 1 : 0);
        max_diameter_ = std::max(max_diameter_, 2.0 * p.radius);
    }
    // Share weights of the relaxation: 1 (equal split) or 1/m (mass split); 0 for static circles.
    const bool by_mass = collisions_ && collisions_->split == MassSplit::mass;
    share_weight_.resize(n);
    for (std::size_t i = 0; i < n; ++i) share_weight_[i] = fixed_[i] ? 0.0 : (by_mass ? inv_mass_[i] : 1.0);
    by_id_ = {def.forces, mass_, inv_mass_, radius_, fixed_}; // the arrays below move with renumber()
    grid_.keep_cells(kCellHysteresis);
    bodies_.body.resize(n);
    bodies_.id.resize(n);
    slot_.resize(n);
    bodies_.walls = collisions_ && collisions_->window;
    bodies_.width = width_;
    bodies_.height = height_;
    if (collisions_) {
        contact_.sweeps = collisions_->velocity_sweeps;
        contact_.threshold = collisions_->restitution_threshold;
        contact_.wall_e = collisions_->wall_restitution;
        contact_.wall_mu = collisions_->wall_friction;
        contact_.h = h_;
        const bool any = contact_.wall_e > 0.0 || contact_.wall_mu > 0.0 ||
                         std::any_of(def.particles.begin(), def.particles.end(),
                                     [](const ParticleDef& p) { return p.restitution > 0.0 || p.friction > 0.0; });
        if (any) {
            for (const ParticleDef& p : def.particles) material_.push_back({p.restitution, p.friction});
            material_k_.resize(n);
            contact_.material = &material_k_;
        }
        if (collisions_->response == ContactResponse::velocity) separate_initial_overlaps(progress);
    }
    // Only a world whose collision stage uses the grid renumbers (see keeps_positions_by_id).
    if (!(collisions_ && collisions_->circles && collisions_->broad_phase == BroadPhase::grid)) renumber_sorts_ = 0;
}

// Circles placed overlapping are pushed apart before the first step, as positions only: they
// start where they touch, at the velocities the scene gave them. Without this the first step's
// push would be speed (two circles 0.25 m into each other would fly apart). Circles that cannot
// fit in their window get kMaxJammedSeparationPasses, not kMaxInitialSeparationPasses: their
// overlaps cannot all go (constants.h).
void Solver::separate_initial_overlaps(const SeparationProgress& progress) {
    if (!collisions_->circles || size() < 2) return;
    const bool grid = collisions_->broad_phase == BroadPhase::grid;
    const bool jammed = collisions_->window && moving_circles_cannot_fit(radius_, fixed_, width_, height_);
    const int max_passes = jammed ? kMaxJammedSeparationPasses : kMaxInitialSeparationPasses;
    separation_.cap = max_passes;
    for (int pass = 0; pass < max_passes; ++pass) {
        separation_.passes = pass + 1;
        // Plain passes first, so circles end where they touch; a jam still spreading after
        // kSeparationPlainPasses is over-relaxed (constants.h).
        bodies_.omega = pass >= kSeparationPlainPasses ? kSeparationOverRelaxation : 1.0;
        if (grid) grid_.build(state_.x, max_diameter_, pool_.get());
        gather(grid ? grid_.order().data() : nullptr);
        const std::vector<Body> before = bodies_.body;
        relax_and_clamp(1);
        bodies_.omega = 1.0; // the steps' pushes are never over-relaxed
        if (progress) progress(separation_.passes, max_passes);
        // Done once no circle moved by more than rounding: exactly touching rows can pass one
        // ulp back and forth between two circles for ever (a 70 × 70 hexagonal pile spent all
        // 20,000 passes, 7 s, moving two circles by 2.2e-16 m each pass).
        const double settled = kInitialSeparationSettled * std::max(width_, height_);
        double moved = 0.0;
        for (std::size_t k = 0; k < size(); ++k)
            moved =
                std::max({moved, std::abs(bodies_.body[k].x - before[k].x), std::abs(bodies_.body[k].y - before[k].y)});
        if (!(moved > settled)) return;
        for (std::size_t k = 0; k < size(); ++k) {
            const std::size_t i = slot_[k];
            state_.x[2 * i] = bodies_.body[k].x;
            state_.x[2 * i + 1] = bodies_.body[k].y;
        }
    }
    separation_.stopped_at_cap = true; // every pass moved some circle by more than rounding
}

Solver::~Solver() = default;

std::vector<double>* Solver::kept_velocity() {
    const Method m = settings_.method;
    return m == Method::leapfrog ? &state_.v_prev : velocity_is_state(m) ? &state_.v : nullptr;
}

std::span<const double> Solver::constant_acceleration() {
    // Forces that change with neither t, x nor v (gravity, uniform winds) give every step the
    // same accelerations: worked out once, then read where they are (a pile spent 5 % of its
    // time working them out again, and then 1.8 % of pile_100k's on 2 threads copying them).
    if (!constant_forces_) return {};
    if (constant_a_.size() != state_.dof()) {
        constant_a_.resize(state_.dof());
        accelerations(state_.t, state_.x, {}, constant_a_);
    }
    return constant_a_;
}

void Solver::acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) {
    if (const std::span<const double> c = constant_acceleration(); !c.empty() && c.size() == a.size()) {
        const double* from = c.data();
        double* to = a.data();
        parallel_chunks(size(), [=](std::size_t begin, std::size_t end) {
            std::copy(from + 2 * begin, from + 2 * end, to + 2 * begin);
        });
        return;
    }
    accelerations(t, x, v, a);
}

void Solver::acceleration_by_id(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) {
    if (id_of_slot_.empty()) { // slot = id
        acceleration(t, x, v, a);
        return;
    }
    accelerations({by_id_.forces, by_id_.mass, by_id_.inv_mass, by_id_.fixed}, t, x, v, a);
}

void Solver::accelerations(double t, std::span<const double> x, std::span<const double> v, std::span<double> a) {
    accelerations({forces_, mass_, inv_mass_, fixed_}, t, x, v, a);
}

void Solver::accelerations(const ForceParticles& p, double t, std::span<const double> x, std::span<const double> v,
                           std::span<double> a) {
    const ForceInputs in{x, v, p.mass, p.fixed};
    const bool springs = !p.forces.springs.empty();
    const std::span<const double> inv_mass = p.inv_mass;
    // Per-particle forces in parallel ranges; springs (two particles each) after, in order.
    auto per_particle = [&](std::size_t begin, std::size_t end) {
        std::fill(a.begin() + 2 * begin, a.begin() + 2 * end, 0.0);
        if (p.forces.empty()) return;
        accumulate_particle_forces(p.forces, t, in, a, begin, end);
        if (springs) return; // a = f/m once the springs are in
        for (std::size_t i = begin; i < end; ++i) {
            a[2 * i] *= inv_mass[i];
            a[2 * i + 1] *= inv_mass[i];
        }
    };
    parallel_chunks(size(), per_particle);
    if (!springs) return;
    accumulate_spring_forces(p.forces, in, a);
    parallel_chunks(size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            a[2 * i] *= inv_mass[i];
            a[2 * i + 1] *= inv_mass[i];
        }
    });
}

void Solver::step() {
    integrate();
    finite_checked_ = false;
    if (collisions_) resolve_collisions(); // the write-back checks what it writes
    check_finite();
}

void Solver::integrate() {
    auto loop = [this](std::size_t n, auto&& fn) { parallel_chunks(n, fn); };
    vbx::step(settings_, h_, *this, state_, loop);
    velocity_synced_ = velocity_is_state(settings_.method);
}

// The collision stage: bin the circles, copy them out in grid order (neighbours close in
// memory), relax and clamp `passes` times, and write the moved positions back.
void Solver::resolve_collisions() {
    const CollisionDef& c = *collisions_;
    const bool grid = c.circles && c.broad_phase == BroadPhase::grid;
    if (c.warm_start && contacts_listed_) solve_impulses(); // the last step's contacts, in its grid order
    if (grid) {
        grid_.build(state_.x, max_diameter_, pool_.get(), slot_of_id_); // cells in id order
        if (renumber_sorts_ > 0 && grid_.sorts() - renumbered_at_ >= renumber_sorts_) renumber();
    }
    // The grid's order as the last step's: the bodies' ids, radii and weights stand.
    const bool same_order = grid && gathered_sorts_ == grid_.sorts();
    gather(grid ? grid_.order().data() : nullptr, c.response == ContactResponse::velocity, same_order);
    gathered_sorts_ = grid ? grid_.sorts() : kNoSort;
    relax_and_clamp(c.passes);
    if (c.response == ContactResponse::positions) {
        scatter();
        return;
    }
    solve_contact_velocities();
    scatter_with_velocities();
}

void Solver::relax_and_clamp(int passes) {
    const CollisionDef& c = *collisions_;
    const bool grid = c.circles && c.broad_phase == BroadPhase::grid;
    // The first Gauss–Seidel pass walks the grid and lists the pairs near contact; the later
    // passes and the velocity pass solve only those (kContactListMargin). Within a step only the
    // passes' own pushes move the circles, so a later pass misses a pair only if the pushes
    // close it by a tenth of its radii, and the next step's walk meets it. On pile_20k at
    // 2 substeps x 3 passes the later passes take 0.56x the time of a walk each
    // (docs/performance.md "Later passes over the list").
    contacts_listed_ = grid && c.mode == RelaxMode::gauss_seidel && c.response == ContactResponse::velocity;
    for (int pass = 0; pass < passes; ++pass) {
        if (c.circles) {
            if (contacts_listed_ && pass > 0)
                relax_pass_listed(bodies_, contacts_, *pool_);
            else if (grid)
                relax_pass(c.mode, grid_, bodies_, *pool_, contacts_listed_ ? &contacts_ : nullptr);
            else
                relax_pass_all_pairs(c.mode, bodies_);
        }
        if (c.window && !(c.circles && grid)) clamp_to_window(bodies_, width_, height_, *pool_); // relax_pass clamps
    }
}

// Particle i's velocity in this step: (x − x_prev)/h for the Verlet family, else the one kept.
std::pair<double, double> Solver::step_velocity(std::size_t i, const std::vector<double>* kept) const {
    if (kept) return {(*kept)[2 * i], (*kept)[2 * i + 1]};
    return {(state_.x[2 * i] - state_.x_prev[2 * i]) / h_, (state_.x[2 * i + 1] - state_.x_prev[2 * i + 1]) / h_};
}

// The impulse pass over the contacts the last step listed, with the bodies still in its grid
// order at the positions it ended with: the velocities after the forces go in, and the
// change the impulses make moves each centre by h times it (docs/physics.md "Contacts").
void Solver::solve_impulses() {
    std::vector<double>* kept = kept_velocity();
    motion_.resize(size());
    parallel_chunks(size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const auto [vx, vy] = step_velocity(slot_[k], kept);
            motion_[k] = {vx, vy, vx, vy};
        }
    });
    impulse_pass(contacts_, bodies_, motion_, contact_, impulses_[0], impulses_[1], *pool_);
    std::swap(impulses_[0], impulses_[1]);
    parallel_chunks(size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = slot_[k];
            const Motion& v = motion_[k];
            const double dx = v.vx - v.ax, dy = v.vy - v.ay;
            state_.x[2 * i] += h_ * dx, state_.x[2 * i + 1] += h_ * dy;
            if (kept) (*kept)[2 * i] += dx, (*kept)[2 * i + 1] += dy;
        }
    });
    state_.positions_changed();
}

// ṽ, the velocity before the position passes, and v, the velocity they leave (PBD's
// (x − x_prev)/h for the Verlet family; v + Δx/h for methods that keep v), per body in grid
// order; then the contacts' velocity pass.
void Solver::solve_contact_velocities() {
    if (contact_.material) {
        start_.resize(2 * size());
        contact_.start = start_.data();
        at_wall_.assign(size(), 0);
        contact_.at_wall = at_wall_.data();
    }
    // gather() left motion_[k] = {x, y, q} in grid order: the centre before the position passes
    // and, for the Verlet family, x_prev (else the kept velocity). The set-up is then arithmetic
    // on arrays alone, compiled to vectors: as scalar code beside the state's scattered loads,
    // its four divisions by h a circle took 8.6 % of pile_20k's time.
    const double h = h_;
    const bool verlet = kept_velocity() == nullptr;
    const bool material = contact_.material != nullptr;
    parallel_chunks(size(), [&, h, verlet, material](std::size_t begin, std::size_t end) {
        Motion* __restrict const motion = motion_.data();
        const Body* __restrict const body = bodies_.body.data();
        double* __restrict const start = start_.data();
        auto setup = [&](auto is_verlet) {
            for (std::size_t k = begin; k < end; ++k) {
                const double x = motion[k].vx, y = motion[k].vy;
                const double ax = is_verlet ? (x - motion[k].ax) / h : motion[k].ax;
                const double ay = is_verlet ? (y - motion[k].ay) / h : motion[k].ay;
                motion[k] = {ax + (body[k].x - x) / h, ay + (body[k].y - y) / h, ax, ay};
            }
        };
        if (material)
            for (std::size_t k = begin; k < end; ++k) start[2 * k] = motion[k].vx, start[2 * k + 1] = motion[k].vy;
        if (verlet)
            setup(std::true_type{});
        else
            setup(std::false_type{});
    });
    if (collisions_->circles && collisions_->broad_phase == BroadPhase::grid)
        velocity_pass(grid_, contacts_listed_ ? &contacts_ : nullptr, bodies_, motion_, contact_, velocity_scratch_,
                      *pool_);
    else
        velocity_pass_all_pairs(bodies_, motion_, contact_, collisions_->circles);
}

void Solver::scatter_with_velocities() {
    std::vector<double>* kept = kept_velocity();
    double* const mirror = keeps_positions_by_id() ? x_by_id_.data() : nullptr; // positions by id, once handed out
    std::atomic<bool> runaway{false};
    parallel_chunks(bodies_.size(), [&](std::size_t begin, std::size_t end) {
        bool any = false; // check_finite's test, on every centre as it is written
        for (std::size_t k = begin; k < end; ++k) {
            any |= is_runaway(bodies_.body[k].x); // no branch: |=, not ||
            any |= is_runaway(bodies_.body[k].y);
            const std::size_t i = slot_[k];
            const Body& b = bodies_.body[k];
            const Motion& v = motion_[k];
            state_.x[2 * i] = b.x;
            state_.x[2 * i + 1] = b.y;
            if (mirror) mirror[2 * bodies_.id[k]] = b.x, mirror[2 * bodies_.id[k] + 1] = b.y;
            if (!kept) { // the velocity the next step uses is (x − x_prev)/h
                state_.x_prev[2 * i] = b.x - h_ * v.vx;
                state_.x_prev[2 * i + 1] = b.y - h_ * v.vy;
            } else {
                (*kept)[2 * i] = v.vx;
                (*kept)[2 * i + 1] = v.vy;
            }
        }
        if (any) runaway.store(true, std::memory_order_relaxed);
    });
    state_.positions_changed();
    finite_checked_ = !runaway.load(std::memory_order_relaxed);
}

void Solver::gather(const std::uint32_t* order, bool with_motion, bool same_order) {
    // With motion: the velocity pass's inputs too, {x, y, x_prev or the kept velocity}.
    const std::vector<double>* q = with_motion ? kept_velocity() : nullptr;
    if (with_motion) {
        motion_.resize(size());
        if (!q) q = &state_.x_prev;
    }
    const std::uint32_t* ids = id_of_slot_.empty() ? nullptr : id_of_slot_.data();
    parallel_chunks(size(), [&](std::size_t begin, std::size_t end) {
        if (same_order) { // ids, radii, weights and materials are where the last gather put them
            for (std::size_t k = begin; k < end; ++k) {
                const std::uint32_t i = slot_[k];
                const double x = state_.x[2 * i], y = state_.x[2 * i + 1];
                bodies_.body[k].x = x, bodies_.body[k].y = y;
                if (q) motion_[k] = {x, y, (*q)[2 * i], (*q)[2 * i + 1]};
            }
            return;
        }
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t i = order ? order[k] : static_cast<std::uint32_t>(k);
            const double x = state_.x[2 * i], y = state_.x[2 * i + 1];
            slot_[k] = i;
            bodies_.id[k] = ids ? ids[i] : i;
            bodies_.body[k] = {x, y, radius_[i], share_weight_[i]};
            if (contact_.material) material_k_[k] = material_[i];
            if (q) motion_[k] = {x, y, (*q)[2 * i], (*q)[2 * i + 1]};
        }
    });
}

void Solver::scatter() {
    // Positions moved by relaxation carry their velocity change with them: implicitly for the
    // Verlet family (x - x_prev), explicitly (v += Δx/h) for methods that keep v.
    std::vector<double>* v = kept_velocity();
    double* const mirror = keeps_positions_by_id() ? x_by_id_.data() : nullptr; // positions by id, once handed out
    parallel_chunks(bodies_.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = slot_[k];
            const Body& b = bodies_.body[k];
            if (v) {
                (*v)[2 * i] += (b.x - state_.x[2 * i]) / h_;
                (*v)[2 * i + 1] += (b.y - state_.x[2 * i + 1]) / h_;
            }
            state_.x[2 * i] = b.x;
            state_.x[2 * i + 1] = b.y;
            if (mirror) mirror[2 * bodies_.id[k]] = b.x, mirror[2 * bodies_.id[k] + 1] = b.y;
        }
    });
    state_.positions_changed();
}

OverlapStats Solver::overlap_stats() {
    if (!collisions_ || !collisions_->circles) return {};
    return overlap_stats_of(positions_by_id(), by_id_.radius, by_id_.fixed, pool_.get());
}

void Solver::check_finite() {
    // A coordinate that is NaN, infinite, or far past any valid scene (scene coordinates are
    // limited to 1e9 m) stops the run. Checked per chunk in parallel, named only when found;
    // the velocity pass's write-back has checked every centre when it found none.
    if (finite_checked_) return;
    auto runaway = [](double q) { return is_runaway(q); };
    std::vector<std::uint8_t>& bad = chunk_bad_;
    bad.assign(pool_->threads(), 0);
    const std::size_t dof = state_.x.size(), tasks = bad.size();
    pool_->run(tasks, [&](std::size_t t) {
        bool any = false;
        for (std::size_t i = t * dof / tasks; i < (t + 1) * dof / tasks; ++i) any |= runaway(state_.x[i]);
        bad[t] = any;
    });
    if (std::find(bad.begin(), bad.end(), 1) == bad.end()) return;
    for (std::size_t i = 0; i < size(); ++i) {
        const double px = state_.x[2 * i], py = state_.x[2 * i + 1];
        if (runaway(px) || runaway(py))
            throw RunError(fmt::format("step {} (t = {:g} s): particle {} has a non-finite or runaway position "
                                       "({}, {}); the step is likely unstable for this scene (see `verletbox check`)",
                                       state_.step, state_.t, id_of_slot_.empty() ? i : id_of_slot_[i], px, py));
    }
}

// The grid's order becomes the slots' order: each array indexed by slot moves circle
// order()[k] to slot k, and the springs' and anchors' ends move with their circles. The
// gather and the write-back then read and write the state almost in order (each sort after
// this one moves a few circles) instead of a cache miss a circle (docs/architecture.md
// "Slots"). The same bits: every per-circle result is the same arithmetic on the same
// numbers, the grid places each cell's circles in id order (slot_of_id_), and every sum over
// circles runs over ids.
void Solver::renumber() {
    const std::span<const std::uint32_t> order = grid_.order();
    const std::size_t n = size();
    if (id_of_slot_.empty()) {
        id_of_slot_.resize(n);
        for (std::size_t k = 0; k < n; ++k) id_of_slot_[k] = static_cast<std::uint32_t>(k);
    }
    auto move = [&](auto& v, std::size_t width) {
        if (v.size() != width * n) return; // not in use (the kept velocity of another method, material)
        std::remove_reference_t<decltype(v)> moved(v.size());
        parallel_chunks(n, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k)
                for (std::size_t c = 0; c < width; ++c) moved[width * k + c] = v[width * order[k] + c];
        });
        v.swap(moved);
    };
    move(id_of_slot_, 1);
    slot_of_id_.resize(n);
    for (std::size_t k = 0; k < n; ++k) slot_of_id_[id_of_slot_[k]] = static_cast<std::uint32_t>(k);
    move(mass_, 1), move(inv_mass_, 1), move(radius_, 1), move(fixed_, 1);
    move(share_weight_, 1), move(material_, 1);
    move(state_.x, 2), move(state_.v, 2), move(state_.x_prev, 2), move(state_.v_prev, 2), move(state_.a, 2);
    move(constant_a_, 2);
    std::vector<std::uint32_t> slot_of(n); // the new slot of each old one
    for (std::size_t k = 0; k < n; ++k) slot_of[order[k]] = static_cast<std::uint32_t>(k);
    for (Spring& sp : forces_.springs) sp.a = slot_of[sp.a], sp.b = slot_of[sp.b];
    for (AnchorSpring& an : forces_.anchors) an.particle = slot_of[an.particle];
    grid_.renumber();
    renumbered_at_ = grid_.sorts();
    ++renumbers_;
    gathered_sorts_ = kNoSort; // the bodies' slots have moved
}

// A per-slot array of two numbers a circle (x and y), by id, in `out`.
std::span<const double> Solver::by_id(std::span<const double> slots, std::vector<double>& out) const {
    if (id_of_slot_.empty()) return slots;
    out.resize(slots.size());
    const std::size_t n = id_of_slot_.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = id_of_slot_[k];
        out[2 * i] = slots[2 * k], out[2 * i + 1] = slots[2 * k + 1];
    }
    return out;
}

std::span<const double> Solver::positions() const {
    if (renumber_sorts_ == 0) return state_.x;
    const std::span<const double> x = positions_by_id();
    positions_handed_out_ = true; // from now on every write-back keeps x_by_id_
    return x;
}

std::span<const double> Solver::positions_by_id() const {
    if (renumber_sorts_ == 0) return state_.x;
    if (!positions_handed_out_ && positions_at_ != state_.step) { // x_by_id_ itself, never state_.x
        positions_at_ = state_.step;
        x_by_id_.resize(state_.x.size());
        if (id_of_slot_.empty())
            std::copy(state_.x.begin(), state_.x.end(), x_by_id_.begin());
        else
            by_id(state_.x, x_by_id_);
    }
    return x_by_id_;
}

std::span<const double> Solver::velocities() {
    const std::span<const double> v = velocities_in_slots();
    if (id_of_slot_.empty()) return v;
    if (velocities_at_ != state_.step) velocities_at_ = state_.step, by_id(v, v_by_id_);
    return v_by_id_;
}

std::span<const double> Solver::velocities_in_slots() {
    if (velocity_synced_) return state_.v;
    velocity_synced_ = true;
    if (!collisions_ || state_.step == 0) {
        sync_velocity(settings_, h_, *this, state_);
        return state_.v;
    }
    // With collisions the second-order term (h/2)a would add the applied forces back without
    // the contact forces that relaxation stands for (a circle resting on the floor would report
    // g h/2 downwards). Report the velocity the next step will use instead, first order:
    // (x_i - x_{i-1})/h for the Verlet family, v_{i-½} for leapfrog.
    if (settings_.method == Method::leapfrog) {
        state_.v = state_.v_prev;
    } else {
        for (std::size_t i = 0; i < state_.dof(); ++i) state_.v[i] = (state_.x[i] - state_.x_prev[i]) / h_;
    }
    return state_.v;
}

double Solver::kinetic_energy() {
    const auto v = velocities();
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        if (!by_id_.fixed[i]) e += 0.5 * by_id_.mass[i] * (v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1]);
    return e;
}

double Solver::potential_energy() const {
    return vbx::potential_energy(by_id_.forces, {positions_by_id(), {}, by_id_.mass, by_id_.fixed});
}

std::string Solver::state_hash() {
    StateHash hash;
    hash.add(positions_by_id());
    hash.add(velocities());
    return hash.hex();
}

} // namespace vbx
