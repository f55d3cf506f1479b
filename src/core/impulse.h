#pragma once
// The impulse pass (docs/physics.md "Contacts"): before the position passes, each contact that
// was there at the end of the last step takes a normal impulse, warm-started from the last
// step's, so that the circles do not fly into each other. It is sequential impulses (Catto
// 2005, "Iterative Dynamics with Temporal Coherence", as in Box2D), one sweep a step. With n the
// unit normal from i to j, vₙ = n·(vⱼ − vᵢ) the relative normal velocity, g the gap at the
// start of the step and λ ≥ 0 the contact's accumulated change of vₙ:
//     warm start   λ = λ_last (0 for a contact the last pass did not have)
//     sweep        λ ← max(λ + target − vₙ, 0),  target = 0 when λ > 0 and g < (r₁ + r₂)·kContactTolerance
//                                                       = −max(g, 0)/h otherwise
// shared as vᵢ −= sᵢ Δλ n, vⱼ += sⱼ Δλ n (sᵢ = wᵢ/(wᵢ + wⱼ)), so momentum is kept. A new contact
// may close its gap within the step (−g/h): nothing is stopped before it touches. A contact
// that held a load keeps vₙ ≥ 0 while it touches: the position passes leave gaps of a few µm
// as they push circles on, and with −g/h there too the pyramid of rest_pyramid.toml fell into
// them every step, pushed out again, and kept moving (2e-6 J a circle after 10 s, 0.57 mm
// sunk, against 0 J and 0 m). Coulomb friction takes tangential relative speed up to μλ. A contact that
// approaches faster than the restitution threshold with e > 0 is left to the velocity pass's
// bounce. The walls are contacts with a static body. The first two passes (no impulses yet,
// then the first full step after the start's half step) are swept until they converge.
// The impulses carry a stack's weight from step to step: without them one Gauss–Seidel position
// pass holds each contact's load with an overlap of order g h², which it pushes out again every
// step. One sweep a step passes a load on by about a row, so a deep pile gains little: the
// floor of pile_5k (100 rows) carries 8 % of the pile's weight by impulses after 20 s. The centres move by h times the
// velocity change; the velocity pass then reads the velocities this pass leaves as the approach ṽ.
#include <cstdint>
#include <vector>

#include "contact.h"
#include "relax.h"
#include "thread_pool.h"

namespace vbx {

/// The impulses of the last impulse pass, for the next one's warm start: the pairs it solved
/// (the last step's listed pairs), each stored with the grid index it was listed from.
struct ImpulseMemory {
    std::vector<std::uint32_t> index_of_id;  // particle id → its grid index in that step
    std::vector<std::uint32_t> begin, count; // per grid index i: its pairs (i, partner) in the arrays below
    std::vector<std::uint32_t> partner;      // per pair: the other grid index, j > i
    std::vector<double> lambda;              // per pair: λ
    std::vector<double> tangent;             // per pair, with friction: this pass's friction impulse
    std::vector<std::uint32_t> wall_ids;     // the circles whose wall impulses are kept
    std::vector<double> wall;                // 4 per particle id (left, right, bottom, top); 0 if not in wall_ids
    std::vector<double> wall_tangent;        // as `wall`, with friction: this pass's friction impulses
    std::int64_t passes = 0;                 // impulse passes run so far, this one included; 0: none
};

/// One impulse pass over `listed` (the last step's pairs, in its grid order: `b` still holds
/// that order, at the positions the step ended with) and over the walls of the circles the
/// last clamp flagged. `m`: per body, in: the velocities after the forces in both v and ṽ
/// (ṽ is read to tell a bounce); out: v solved. `last` holds the last pass's impulses (none
/// when last.passes is 0); this pass's are written to `next` (the caller swaps them). Deterministic for any thread
/// count: the pairs are swept in the lists' order, and lists of one parity share no circle.
void impulse_pass(const ContactLists& listed, const RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p,
                  ImpulseMemory& last, ImpulseMemory& next, ThreadPool& pool);

} // namespace vbx
