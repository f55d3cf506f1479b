#pragma once
// The velocity pass of a contact (docs/physics.md "Contacts"): after the position passes have pushed
// circles apart, each contact's relative velocity is set from what it was before the solve.
// With n the unit normal from circle i to j, v the velocities after the position passes and
// ṽ those before the solve (the approach), per contact and per wall:
//     target vₙ = −e ṽₙ       when ṽₙ < −threshold   (a bounce, restitution e)
//               = max(ṽₙ, 0)  otherwise               (a resting or separating contact)
//     Δvₙ = target − n·(vⱼ − vᵢ), shared as vᵢ −= sᵢ Δvₙ n, vⱼ += sⱼ Δvₙ n (sᵢ = wᵢ/(wᵢ + wⱼ)),
// so a push that removed overlap already there at the start of the step (spawned, left by the
// last step, passed on through neighbours or off a wall) leaves no speed, and momentum is kept
// for the mass split. Coulomb friction then removes tangential relative speed up to μ times the
// normal velocity change target − ṽₙ, and the circles move back by h times the speed it took
// (the step's slide goes with it, so static friction holds on a slope). At a bounce it acts on
// ṽ's tangential speed and goes into ṽ, as the bounce does. Circles do not rotate: friction
// only slides.
// Pairs combine e by the maximum and μ by the geometric mean, as Box2D does.
// A bounce is a collision of its own: ṽ of the pair takes the impulse −(1 + e)ṽₙ, so the contacts
// visited after it see the approach it leaves (pairwise collisions one after the other, each
// keeping energy at e = 1); a pair that overlapped before the passes counts even if a later push
// moved it apart; and after the pass, what is left of the push in the bounced pairs (the part
// one pass hands on between a circle's contacts) is taken back: each cluster of bounced pairs
// leaves with one common push, its momentum-weighted mean (0 when it holds a static circle or
// one a wall acted on), so the pairs leave with ṽ's relative velocities and momentum is kept. A
// bounce off a wall gives ṽ its impulse as well.
#include <cstdint>
#include <vector>

#include "grid.h"
#include "relax.h"
#include "thread_pool.h"

namespace vbx {

/// One circle's velocity in the pass, in the bodies' (grid) order: v, being solved, and ṽ, the
/// velocity before the position passes with the bounces met so far. 32 bytes, aligned like Body.
struct alignas(32) Motion {
    double vx, vy, ax, ay;
};
static_assert(sizeof(Motion) == 32 && alignof(Motion) == 32);

/// Restitution e (0–1) and friction μ of one circle.
struct Material {
    double e = 0.0, mu = 0.0;
};

/// A contact as the velocity pass's later sweeps see it: the pair, its unit normal from i
/// to j and its approach ṽₙ, none of which changes between sweeps (the positions do not
/// move), so a sweep is a dot product and two updates. The shares sᵢ = wᵢ/(wᵢ + wⱼ), sⱼ are
/// worked out again from the bodies, off the chain of rows: 32 bytes a row rather than 48
/// (a dense pile of 100,000 writes and reads some 300,000 rows a step).
struct ContactRow {
    std::uint32_t i, j;
    double nx, ny, an;
};
static_assert(sizeof(ContactRow) == 32);

/// The velocity pass's scratch space, kept from step to step: per task, the pairs that bounced,
/// and per parity the rows that the later sweeps solve again.
struct VelocityScratch {
    std::vector<std::vector<BodyPair>> bounces;
    std::vector<std::vector<ContactRow>> rows[2];
};

struct ContactParams {
    int sweeps = 1;                     // sweeps over the contacts' normal velocities ([collisions] velocity_sweeps)
    double threshold = 1.0;             // m/s: approaches slower than this do not bounce
    double wall_e = 0.0, wall_mu = 0.0; // the window's walls
    double h = 0.0;                     // the step, s (a bounce off a wall mirrors its depth)
    const double* start = nullptr;      // with material: 2 per body in grid order, centres before the passes
    std::uint8_t* at_wall = nullptr;    // with material: 1 per body in grid order, set when a wall acted on it
    /// Per body in grid order; empty when every e and μ is 0 (the pass then does less work).
    const std::vector<Material>* material = nullptr;
};

/// The velocity pass over the contacts the grid finds (bodies and motion in the grid's order),
/// walls first and last when b.walls is set (a bounce off a wall, and friction, also move circles).
/// Deterministic for any thread count, in the Gauss–Seidel relaxation's order (even rows, then
/// odd rows). With `listed`, the pairs the step's first Gauss–Seidel pass listed are the candidates
/// (the same order; see kContactListMargin); without, the grid is walked again.
/// With p.sweeps > 1 the normal velocities of the contacts that did not bounce are solved
/// again, p.sweeps − 1 more times, in the same order, before the bounces are settled.
void velocity_pass(const UniformGrid& grid, const ContactLists* listed, RelaxBodies& b, std::vector<Motion>& m,
                   const ContactParams& p, VelocityScratch& scratch, ThreadPool& pool);

/// The same over all pairs i < j in index order (the all-pairs broad phase); with `circles`
/// false, the walls only.
void velocity_pass_all_pairs(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, bool circles);

} // namespace vbx
