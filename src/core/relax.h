#pragma once
// Relaxation (docs/physics.md "Collisions"): move each overlapping pair of circles apart along the line of
// centres until they touch. For a pair with d = c₂ - c₁, û = d/‖d‖, δ = ‖d‖ - r₁ - r₂ < 0:
//     c₁ ← c₁ + s₁ δ û,   c₂ ← c₂ - s₂ δ û,
// with shares s₁ + s₂ = 1 (½ each by default, by inverse mass as an option, 0 for a static
// circle). The slide writes c₁ = c₁ - 0.5δû; with its own δ < 0 that pulls the circles
// together, against its "desloca no sentido contrário".
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include <verletbox/collision_def.h>
#include <verletbox/world.h> // OverlapStats

#include "grid.h"
#include "thread_pool.h"

namespace vbx {

/// True when the moving circles cannot all fit in a width × height window without overlapping:
/// their area is more than the window's, or, all of one radius, more than π/(2√3) of it (the
/// densest packing of equal circles). Static circles are left out. A sufficient test, not a
/// necessary one: circles that pass it may still not fit.
bool moving_circles_cannot_fit(std::span<const double> radius, std::span<const std::uint8_t> fixed, double width,
                               double height);

/// One circle as the passes see it: centre, radius, share weight w (1 or 1/m; 0 for static
/// circles). 32 bytes aligned to 32 (std::vector allocates it aligned), so two records fill a
/// 64-byte line and none straddles two.
struct alignas(32) Body {
    double x, y, r, w;
};
static_assert(sizeof(Body) == 32 && alignof(Body) == 32);

/// Two bodies by their index in grid order, i < j.
struct BodyPair {
    std::uint32_t i, j;
    auto operator<=>(const BodyPair&) const = default;
};

/// The pairs a Gauss–Seidel pass found near contact (kContactListMargin), in the pass's order:
/// per parity (even rows, then odd rows), one list per thread's block of rows (row_blocks).
struct ContactLists {
    std::vector<std::vector<BodyPair>> parity[2];
    // Each list's length after each of its rows, so that a later stage can split the pairs
    // at rows of its own choosing (rows of one parity are independent; pairs of one row are not).
    std::vector<std::vector<std::uint32_t>> row_ends[2];
};

/// Circles in grid order, with their particle ids (for the coincident-centre direction).
struct RelaxBodies {
    std::vector<Body> body;
    std::vector<std::uint32_t> id;
    std::vector<double> dx, dy; // Jacobi's accumulated corrections
    // The window walls as Gauss–Seidel's pairs see them (see relax_pass); none when not set.
    bool walls = false;
    double width = 0.0, height = 0.0;
    // 1 for each moving circle the last clamp left touching a wall (see touches_wall): the
    // velocity pass's walls visit only these when no contact has restitution or friction (a
    // pile's walls touch a few hundred of its circles).
    std::vector<std::uint8_t> touching_wall;
    // The pushes' over-relaxation: each Gauss–Seidel overlap pushed omega times over, each
    // Jacobi circle moved omega times its summed corrections. 1 in every step; the separation
    // before the first step raises it for a jam that spreads slowly
    // (Solver::separate_initial_overlaps).
    double omega = 1.0;
    std::size_t size() const { return body.size(); }
};

/// Circle c kept inside [0, width] × [0, height]: its centre clamped to [r, size − r] on each
/// axis, or held at the middle of an axis narrower than the circle (clamp_to_window, one circle).
inline void keep_in_window(Body& c, double width, double height) {
    if (2.0 * c.r > width || 2.0 * c.r > height) [[unlikely]] {
        c.x = 2.0 * c.r > width ? 0.5 * width : std::clamp(c.x, c.r, width - c.r);
        c.y = 2.0 * c.r > height ? 0.5 * height : std::clamp(c.y, c.r, height - c.r);
        return;
    }
    const double hi_x = width - c.r, hi_y = height - c.r;
    c.x = c.x > c.r ? c.x : c.r;
    c.y = c.y > c.r ? c.y : c.r;
    c.x = c.x < hi_x ? c.x : hi_x;
    c.y = c.y < hi_y ? c.y : hi_y;
}

/// A circle within the contact tolerance of a wall: one of its gaps to the window's four walls
/// below r·kContactTolerance, each computed as the velocity pass's walls compute it.
inline bool touches_wall(const Body& c, double width, double height, double tolerance) {
    const double touch = c.r * tolerance;
    return (c.x - c.r < touch) | (width - c.r - c.x < touch) | (c.y - c.r < touch) | (height - c.r - c.y < touch);
}

/// Calls fn(k) for each circle b.touching_wall flags, in index order. Eight flags at a time: a
/// word of zeros (nearly all of a pile's) is passed over at once.
template <class Fn>
void for_each_touching_wall(const RelaxBodies& b, std::size_t begin, std::size_t end, Fn&& fn) {
    const std::size_t words = (end - begin) / 8;
    const std::uint8_t* flag = b.touching_wall.data() + begin;
    for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t bits;
        std::memcpy(&bits, flag + 8 * w, 8);
        if (bits == 0) continue;
        for (std::size_t k = 8 * w; k < 8 * w + 8; ++k)
            if (flag[k]) fn(begin + k);
    }
    for (std::size_t k = 8 * words; k < end - begin; ++k)
        if (flag[k]) fn(begin + k);
}

/// 1/w when it is exact, that is, when w is a power of two in the normal range (two circles of
/// weight 1 have w = 2). x · inv then rounds exactly as x / w does, bit for bit, and costs a
/// multiply's latency instead of a division's. False (inv untouched) for any other w.
inline bool exact_reciprocal(double w, double& inv) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(w);
    const std::uint64_t exponent = bits >> 52; // the sign bit as well: negative w is refused
    if ((bits & ((std::uint64_t{1} << 52) - 1)) != 0 || exponent == 0 || exponent >= 2046) return false;
    inv = std::bit_cast<double>((2046 - exponent) << 52); // 2^-(e - 1023), biased: 1023 - (e - 1023)
    return true;
}

/// Direction to separate two circles whose centres coincide: a fixed pseudo-random unit vector
/// for the pair (lo, hi) of ids, pointing from lo to hi. Never NaN, the same on every run.
void coincident_direction(std::uint32_t lo, std::uint32_t hi, double& ux, double& uy);

/// One relaxation pass over the pairs the grid finds (bodies in the grid's order).
/// Deterministic for any thread count: Jacobi sums each circle's corrections in a fixed
/// neighbour order; Gauss–Seidel runs even grid rows, then odd rows, each row in cell order,
/// and rows of one parity share no circle.
/// With `walls` set, a Gauss–Seidel push that would take a circle further out of the window is
/// stopped at the wall and the rest goes to its partner: a wall does not move, so a circle
/// against it takes none of the correction that points into it (without this, a heavy circle
/// on a light one on the floor sinks into it: the light one takes 1000/1001 of each push and
/// the clamp moves it back). Jacobi, the slides' method, clamps only after the pass.
/// With `listed` (Gauss–Seidel only), the pass also lists the pairs it finds near contact.
/// With `walls` set, the pass ends with every moving circle clamped into the window, as
/// clamp_to_window(b, b.width, b.height) after it would leave them (and flagged the same way).
void relax_pass(RelaxMode mode, const UniformGrid& grid, RelaxBodies& b, ThreadPool& pool,
                ContactLists* listed = nullptr);

/// A Gauss–Seidel pass over the pairs a listing relax_pass left in `listed`, in their order,
/// each corrected as that pass corrects it, then the clamp. The list holds every pair the grid
/// pass would find overlapping unless the pair has closed by more than kContactListMargin of
/// its radii since it was listed; then the two passes give the same bits. Rows of one parity
/// share no circle, so each list runs on its own task and the result does not depend on the
/// thread count. Plain pushes only (RelaxBodies::omega = 1, as in every step).
void relax_pass_listed(RelaxBodies& b, const ContactLists& listed, ThreadPool& pool);

/// The O(N²) oracle: the same pass over all pairs i < j in index order.
void relax_pass_all_pairs(RelaxMode mode, RelaxBodies& b);

/// Keep each moving circle inside [0, width] × [0, height]: its centre in [r, size - r], or at
/// the middle where the circle is wider than the window. Flags the circles it leaves touching
/// a wall in b.touching_wall.
void clamp_to_window(RelaxBodies& b, double width, double height, ThreadPool& pool);

/// Overlap statistics over every pair the grid finds (each pair once), leaving out pairs of
/// two static circles (pegs may overlap each other by design).
OverlapStats overlap_stats(const UniformGrid& grid, const RelaxBodies& b);

/// Overlap statistics of circles at `xy` (2N) with radii `radius` (N); `fixed` marks static
/// circles. Bins them on its own grid: for any engine's state (verletbox's or Box2D's).
OverlapStats overlap_stats_of(std::span<const double> xy, std::span<const double> radius,
                              std::span<const std::uint8_t> fixed, ThreadPool* pool = nullptr);

/// The pairs (lo id, hi id) that overlap, sorted: what the broad phase must find.
std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs(const UniformGrid& grid, const RelaxBodies& b);
std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs_all(const RelaxBodies& b);

} // namespace vbx
