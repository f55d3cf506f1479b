#pragma once
// The solver behind vbx::World (verletbox/world.h): the particle world's flat arrays, the grid
// and the contact passes, advanced by Solver::step(). Inside, the arrays are indexed by slot,
// which starts as the particle id and becomes the grid's order from time to time (renumber());
// everything public speaks ids.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <memory>
#include <optional>

#include <verletbox/world.h> // InitialSeparation, SeparationProgress
#include <verletbox/world_def.h>

#include "constants.h"
#include "contact.h"
#include "forces.h"
#include "grid.h"
#include "impulse.h"
#include "integrators.h"
#include "relax.h"
#include "thread_pool.h"

namespace vbx {

class Solver {
public:
    /// `def` already checked (check_world_def). `threads`: workers for the parallel stages.
    /// `renumber_sorts`: grid sorts between renumberings (renumber()), 0 for none; by default
    /// kRenumberSorts from kRenumberCircles circles on, else none. The results are the same
    /// bits whatever it is. `progress`: told after each pass of the initial separation.
    Solver(const WorldDef& def, unsigned threads, std::optional<std::uint64_t> renumber_sorts = std::nullopt,
           const SeparationProgress& progress = {});
    ~Solver();

    /// One step h: integrate the declared forces, relax overlaps and clamp to the window (when
    /// the scene declares collisions), then check that the state is finite.
    void step();

    std::size_t size() const { return mass_.size(); }
    double time() const { return state_.t; }
    std::int64_t steps_taken() const { return state_.step; }
    std::int64_t force_evaluations() const { return state_.force_evals; }
    /// 2N, x0 y0 x1 y1 … by id: one array for the solver's life from the first call on, which
    /// follows it as it steps (the Python module hands out views of it).
    std::span<const double> positions() const;
    /// Velocities at the current time (reconstructed for the Verlet family; see sync_velocity).
    std::span<const double> velocities();
    std::span<const double> masses() const { return by_id_.mass; }
    std::span<const double> radii() const { return by_id_.radius; }
    std::span<const std::uint8_t> fixed() const { return by_id_.fixed; }
    /// How the separation of circles placed overlapping went (passes 0 without collisions).
    const InitialSeparation& initial_separation() const { return separation_; }
    /// How many times the arrays have taken the grid's order (renumber()).
    std::uint64_t renumbers() const { return renumbers_; }

    double kinetic_energy();
    /// Overlaps and contacts of the current state (none without collisions).
    OverlapStats overlap_stats();
    unsigned threads() const { return pool_->threads(); }
    /// The solver's threads, for tests that fix how its stages are split (ThreadPool::fix_shares).
    ThreadPool& pool() { return *pool_; }
    double potential_energy() const;
    /// FNV-1a over the raw bits of positions and velocities at the current time.
    std::string state_hash();

    /// q'' = f(t, x, v)/m for every coordinate, by slot: the System the integrators advance.
    void acceleration(double t, std::span<const double> x, std::span<const double> v, std::span<double> a);
    /// The same for a state given by id (World::acceleration).
    void acceleration_by_id(double t, std::span<const double> x, std::span<const double> v, std::span<double> a);
    /// The accelerations when the forces are constant (ForceSet::constant()), worked out once;
    /// empty otherwise. The Verlet family reads them in place (integrators.h).
    std::span<const double> constant_acceleration();

private:
    std::uint64_t renumber_sorts_; // 0 unless the collision stage uses the grid
    // Positions by id in x_by_id_, written by every write-back: once positions() has handed
    // them out, in a solver that renumbers (else its state is by id). Until then internal
    // readers have them worked out when asked (positions_by_id): the write-back's scattered
    // writes by id took 3.7 % of pile_100k's time on 2 threads.
    bool keeps_positions_by_id() const { return renumber_sorts_ > 0 && positions_handed_out_; }
    std::span<const double> positions_by_id() const;
    /// What the forces read of the particles: by slot, or by id.
    struct ForceParticles {
        const ForceSet& forces;
        std::span<const double> mass, inv_mass;
        std::span<const std::uint8_t> fixed;
    };
    /// acceleration() worked out from the forces.
    void accelerations(double t, std::span<const double> x, std::span<const double> v, std::span<double> a);
    void accelerations(const ForceParticles& p, double t, std::span<const double> x, std::span<const double> v,
                       std::span<double> a);
    /// Every kRenumberSorts grid sorts: the slots take the grid's order.
    void renumber();
    std::span<const double> by_id(std::span<const double> slots, std::vector<double>& out) const;
    std::span<const double> velocities_in_slots();
    void integrate();
    void resolve_collisions();
    void separate_initial_overlaps(const SeparationProgress& progress);
    /// state → bodies_ in `order` (null: id order); with_motion: also the velocity pass's inputs
    /// into motion_ (see solve_contact_velocities).
    /// same_order: `order` is the one the last gather used, so only the centres (and motion) are
    /// copied.
    void gather(const std::uint32_t* order, bool with_motion = false, bool same_order = false);
    void relax_and_clamp(int passes);
    void scatter();                  // bodies_ → state, carrying the velocity change
    void solve_impulses();           // the impulse pass, before the position passes
    void solve_contact_velocities(); // the velocity pass (ContactResponse::velocity)
    void scatter_with_velocities();  // bodies_ and motion_ → state
    /// The velocity the method keeps as state (v_prev, v_{i-½}, for leapfrog; v for Euler, RK4,
    /// velocity Verlet); null for the Verlet family, whose velocity is x − x_prev.
    std::vector<double>* kept_velocity();
    /// Particle i's velocity in this step: (x − x_prev)/h, or kept's (kept_velocity()).
    std::pair<double, double> step_velocity(std::size_t i, const std::vector<double>* kept) const;
    void check_finite();
    template <class Fn>
    void parallel_chunks(std::size_t n, Fn&& fn);

    IntegratorSettings settings_;
    double h_;
    ForceSet forces_;
    bool constant_forces_ = false;   // ForceSet::constant(): see constant_acceleration()
    std::vector<double> constant_a_; // the accelerations, once worked out
    IntegratorState state_;
    bool velocity_synced_ = true;
    // By slot. The slot of the body in grid place k is slot_[k]; its id is id_of_slot_[slot],
    // or the slot itself while id_of_slot_ is empty (before the first renumber()).
    std::vector<double> mass_, inv_mass_, radius_;
    std::vector<std::uint8_t> fixed_;
    std::vector<std::uint32_t> id_of_slot_, slot_of_id_, slot_;
    std::uint64_t renumbered_at_ = 0; // grid_.sorts() at the last renumber()
    std::uint64_t renumbers_ = 0;
    struct ById { // as the definition gave them, for the public accessors
        ForceSet forces;
        std::vector<double> mass, inv_mass, radius;
        std::vector<std::uint8_t> fixed;
    } by_id_;
    mutable std::vector<double> x_by_id_;    // see keeps_positions_by_id()
    mutable std::int64_t positions_at_ = -1; // the step x_by_id_ was worked out at, until handed out
    mutable bool positions_handed_out_ = false;
    std::vector<double> v_by_id_; // velocities() by id, at step velocities_at_
    std::int64_t velocities_at_ = -1;
    std::vector<double> share_weight_;    // relaxation: 1 or 1/m, 0 for static circles
    std::vector<std::uint8_t> chunk_bad_; // check_finite: one flag a thread
    bool finite_checked_ = false;         // this step's write-back found every centre finite

    std::optional<CollisionDef> collisions_;
    double width_, height_, max_diameter_ = 0.0;
    InitialSeparation separation_;
    std::unique_ptr<ThreadPool> pool_;
    UniformGrid grid_;
    static constexpr std::uint64_t kNoSort = ~std::uint64_t{0};
    std::uint64_t gathered_sorts_ = kNoSort; // grid_.sorts() when resolve_collisions last gathered
    RelaxBodies bodies_;
    ContactLists contacts_;             // later passes, velocity pass: the first pass's pairs
    bool contacts_listed_ = false;      // this step's relaxation filled contacts_
    std::vector<Motion> motion_;        // velocity pass: per body in grid order
    std::vector<double> start_;         // velocity pass: centres before the position passes, grid order
    std::vector<std::uint8_t> at_wall_; // velocity pass: a wall acted on the body this step, grid order
    VelocityScratch velocity_scratch_;  // velocity pass: bounced pairs and rows, per task
    std::vector<Material> material_;    // per particle id; empty when every e and μ is 0
    std::vector<Material> material_k_;  // material_ in grid order, for the pass
    ContactParams contact_;
    ImpulseMemory impulses_[2]; // the impulse pass: the last pass's, and the one being written
};

} // namespace vbx
