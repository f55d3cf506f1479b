#pragma once
// What a scene's [collisions] block declares: plain data shared by the scene and the solver.

#include <verletbox/names.h>

namespace vbx {

enum class RelaxMode {
    jacobi,       // the slides: sum every circle's corrections, then move them all
    gauss_seidel, // move each pair at once, in a fixed order
};

enum class MassSplit {
    equal, // each of a pair moves half of the overlap (the slides); breaks momentum for unequal masses
    mass,  // each moves in proportion to the other's mass (by inverse mass): momentum is kept
};

enum class BroadPhase {
    grid,      // uniform grid, cell = largest diameter: O(N)
    all_pairs, // every pair: O(N²), the oracle
};

/// What a contact does to velocities (docs/physics.md "Contacts").
enum class ContactResponse {
    velocity,  // position passes move positions only; a velocity pass then sets each contact's
               // normal velocity from its approach before the solve (restitution, friction)
    positions, // the slides: the velocity is whatever the position corrections leave, so an
               // overlap present at the start of a step becomes outward speed
};

template <>
struct EnumNames<RelaxMode> {
    static constexpr EnumName<RelaxMode> rows[] = {{RelaxMode::jacobi, "jacobi"},
                                                   {RelaxMode::gauss_seidel, "gauss-seidel"}};
};
template <>
struct EnumNames<MassSplit> {
    static constexpr EnumName<MassSplit> rows[] = {{MassSplit::equal, "equal"}, {MassSplit::mass, "mass"}};
};
template <>
struct EnumNames<BroadPhase> {
    static constexpr EnumName<BroadPhase> rows[] = {{BroadPhase::grid, "grid"}, {BroadPhase::all_pairs, "all-pairs"}};
};
template <>
struct EnumNames<ContactResponse> {
    static constexpr EnumName<ContactResponse> rows[] = {{ContactResponse::velocity, "velocity"},
                                                         {ContactResponse::positions, "positions"}};
};

struct CollisionDef {
    int passes = 1; // relaxation passes per step
    /// Sweeps of the velocity pass over the contacts' normal velocities a step (the velocity
    /// response): one hands a push on by about one contact. Two by default, the fewest that
    /// bring pile_5k below 1e-6 J a circle by 30 s (median over 48 jitter seeds); each costs
    /// about a tenth of a dense pile's step (docs/physics.md "Contacts").
    int velocity_sweeps = 2;
    RelaxMode mode = RelaxMode::gauss_seidel;
    MassSplit split = MassSplit::mass;
    BroadPhase broad_phase = BroadPhase::grid;
    ContactResponse response = ContactResponse::velocity;
    bool circles = true;                // relax overlapping circle pairs
    bool window = true;                 // keep circles inside the window
    double restitution_threshold = 1.0; // m/s: slower approaches do not bounce (as Box2D's default)
    double wall_restitution = 0.0, wall_friction = 0.0;
    /// An impulse pass before the position passes, warm-started from the last step's impulses
    /// (docs/physics.md "Contacts"): stacks and piles placed at rest stay at rest. Needs
    /// Gauss–Seidel on the grid with the velocity response; costs 1.5-1.7x the step's time.
    bool warm_start = false;
};

} // namespace vbx
