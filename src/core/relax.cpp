#include "relax.h"

#include "constants.h"
#include "kernels.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rng.h"

namespace vbx {

namespace {

/// The correction of an overlapping pair: circle i moves by  w_i·f·(dx, dy)  and circle j by
/// -w_j·f·(dx, dy), where d = c_j - c_i and f = δ / (‖d‖ (w_i + w_j)), δ = ‖d‖ - r_i - r_j < 0.
/// That is  s_i δ û  with û = d/‖d‖ and s_i = w_i/(w_i + w_j): one division for both.
/// False when the circles do not overlap or neither can move.
inline bool correction(const RelaxBodies& b, std::size_t i, std::size_t j, double& dx, double& dy, double& f) {
    const Body& p = b.body[i];
    const Body& q = b.body[j];
    dx = q.x - p.x;
    dy = q.y - p.y;
    const double reach = p.r + q.r;
    const double d2 = dx * dx + dy * dy;
    if (!(d2 < reach * reach)) return false;
    const double wsum = p.w + q.w;
    if (!(wsum > 0.0)) return false;
    double dist = std::sqrt(d2);
    if (!(dist > 0.0)) { // coincident centres: a fixed unit direction for the pair, never 0/0
        coincident_direction(std::min(b.id[i], b.id[j]), std::max(b.id[i], b.id[j]), dx, dy);
        if (b.id[i] > b.id[j]) {
            dx = -dx;
            dy = -dy;
        }
        dist = 1.0; // (dx, dy) is already a unit vector; δ = -reach
        f = -reach / wsum;
        return true;
    }
    f = (dist - reach) / (dist * wsum);
    return true;
}

// A wall stops a push: if moving `c` by (mx, my) took it further out of [r, size - r] than it
// already was, keep it at the wall (or where it was) and give the refused part to `partner`,
// which was pushed the opposite way.
inline void stop_at_walls(const RelaxBodies& b, Body& c, Body& partner, double mx, double my) {
    auto limit = [](double before, double after, double lo, double hi, double& refused) {
        if (lo > hi) return after; // wider than the window: the clamp holds it at the middle
        const double floor_ = before < lo ? before : lo, ceil_ = before > hi ? before : hi;
        const double kept = after < floor_ ? floor_ : after > ceil_ ? ceil_ : after;
        refused = kept - after;
        return kept;
    };
    double rx = 0.0, ry = 0.0;
    c.x = limit(c.x - mx, c.x, c.r, b.width - c.r, rx);
    c.y = limit(c.y - my, c.y, c.r, b.height - c.r, ry);
    if (partner.w > 0.0) {
        partner.x += rx;
        partner.y += ry;
    }
}

// The centre (x, y) of a circle of radius r is in [r, size - r] on both axes, where
// stop_at_walls keeps every push.
inline bool inside_window(const RelaxBodies& b, double x, double y, double r) {
    return x >= r && x <= b.width - r && y >= r && y <= b.height - r;
}
inline bool inside_window(const RelaxBodies& b, const Body& c) { return inside_window(b, c.x, c.y, c.r); }

// Move the pair by its correction factor f along (dx, dy) (see `correction`), walls included.
// Both circles inside the window after the push: stop_at_walls would refuse nothing (it keeps
// `after` and passes 0 on), so it is skipped. That is the same result bit for bit, and it keeps
// the walls' min/max off the chain of dependent pairs; the branch is all but always taken in
// a pile (pile_20k, 300 frames, 1 thread, medians of 8 alternating runs: 10.7 against 12.5
// ms/frame).
// p's centre is (x, y): p.x and p.y themselves, or a copy the caller holds in registers
// (gauss_seidel_row), stored into p only for the walls' rare path and loaded back after it.
inline void apply_moves(RelaxBodies& b, Body& p, double& x, double& y, Body& q, double px, double py, double qx,
                        double qy) {
    x += px;
    y += py;
    q.x += qx;
    q.y += qy;
    if (b.walls && !(inside_window(b, x, y, p.r) && inside_window(b, q))) [[unlikely]] {
        p.x = x, p.y = y;
        stop_at_walls(b, p, q, px, py);
        stop_at_walls(b, q, p, qx, qy);
        x = p.x, y = p.y;
    }
}
inline void apply_pair(RelaxBodies& b, Body& p, double& x, double& y, Body& q, double dx, double dy, double f) {
    apply_moves(b, p, x, y, q, p.w * f * dx, p.w * f * dy, -q.w * f * dx, -q.w * f * dy);
}

inline void push_pair(RelaxBodies& b, std::size_t i, std::size_t j) {
    double dx, dy, f;
    if (!correction(b, i, j, dx, dy, f)) return;
    f *= b.omega; // the over-relaxation (RelaxBodies::omega); ω = 1 gives the same bits
    Body& p = b.body[i];
    apply_pair(b, p, p.x, p.y, b.body[j], dx, dy, f);
}

// The share of an overlapping pair's separation still to close, 1 − reach/‖d‖, with
// reach/‖d‖ = √d² · (reach/d²): the square root and the division run side by side rather than
// one after the other (Gauss–Seidel is a chain of dependent pairs, so latency is its speed).
inline double overlap_share(double d2, double reach) { return 1.0 - std::sqrt(d2) * (reach / d2); }

// The masked form of `correction` for the hot loops: the same f where the pair overlaps and can
// move, 0 elsewhere, with no branch on the outcome (in a dense pile it is a coin flip).
// Coincident centres (d = 0) return false; the caller takes the exact path for them.
// Circle p is given by its centre (px, py), radius pr and weight pw (see gauss_seidel_row).
inline bool masked_factor(double px, double py, double pr, double pw, const Body& q, double& dx, double& dy,
                          double& f) {
    dx = q.x - px;
    dy = q.y - py;
    const double d2 = dx * dx + dy * dy;
    if (d2 == 0.0) [[unlikely]]
        return false;
    const double reach = pr + q.r, wsum = pw + q.w;
    const double hit = static_cast<double>((d2 < reach * reach) & (wsum > 0.0));
    // f = (‖d‖ - reach) / (‖d‖ wsum) = (1 - reach/‖d‖) / wsum (overlap_share).
    const double ws = wsum > 0.0 ? wsum : 1.0, share = hit * overlap_share(d2, reach);
    // The last division is on the chain too. Where 1/ws is exact (ws a power of two: 2 for two
    // circles of weight 1, as in every pile of unit masses or with the equal split), a multiply
    // by it gives the same bits with a multiply's latency.
    double inv;
    if (exact_reciprocal(ws, inv)) [[likely]]
        f = share * inv;
    else
        f = share / ws;
    return true;
}
inline bool masked_factor(const Body& p, const Body& q, double& dx, double& dy, double& f) {
    return masked_factor(p.x, p.y, p.r, p.w, q, dx, dy, f);
}

// Bodies [begin, end) kept inside [0, width] × [0, height] (clamp_to_window), each flagged in
// `touching` when left touching a wall. Bounds and pointers come in as values: the byte stores
// may alias anything, and would otherwise make the compiler reload them (and divide again) on
// every circle.
inline void clamp_range(Body* body, std::uint8_t* touching, std::size_t begin, std::size_t end, double width,
                        double height) {
    for (std::size_t k = begin; k < end; ++k) {
        Body& c = body[k];
        touching[k] = 0;
        if (c.w <= 0.0) continue; // static circles never move
        keep_in_window(c, width, height);
        touching[k] = touches_wall(c, width, height, kContactTolerance);
    }
}

// The bodies of grid rows [row0, row1) kept inside the window (clamp_range).
inline void clamp_rows(const UniformGrid& g, RelaxBodies& b, int row0, int row1) {
    const auto start = g.cell_start();
    const std::size_t nx = static_cast<std::size_t>(g.nx());
    clamp_range(b.body.data(), b.touching_wall.data(), start[static_cast<std::size_t>(row0) * nx],
                start[static_cast<std::size_t>(std::min(row1, g.ny())) * nx], b.width, b.height);
}

// Jacobi, gathered: each circle sums its own corrections from every neighbour in a fixed
// order (cells row by row, circles in id order), so no two tasks write the same place.
void jacobi_rows(const UniformGrid& g, RelaxBodies& b, int row0, int row1) {
    const auto start = g.cell_start();
    const int nx = g.nx(), ny = g.ny();
    for (int cy = row0; cy < row1; ++cy) {
        for (int cx = 0; cx < nx; ++cx) {
            const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
            for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
                double sx = 0.0, sy = 0.0;
                const double wk = b.body[k].w;
                if (wk > 0.0) {
                    for (int ny2 = std::max(cy - 1, 0); ny2 <= std::min(cy + 1, ny - 1); ++ny2) {
                        const std::size_t row = static_cast<std::size_t>(ny2) * nx;
                        const std::size_t lo = start[row + std::max(cx - 1, 0)];
                        const std::size_t hi = start[row + std::min(cx + 1, nx - 1) + 1];
                        for (std::size_t m = lo; m < hi; ++m) { // three adjacent cells are contiguous
                            if (m == k) continue;
                            double dx, dy, f;
                            if (!masked_factor(b.body[k], b.body[m], dx, dy, f) && !correction(b, k, m, dx, dy, f))
                                continue;
                            sx += wk * f * dx;
                            sy += wk * f * dy;
                        }
                    }
                }
                b.dx[k] = sx;
                b.dy[k] = sy;
            }
        }
    }
}

// One pair of a Gauss–Seidel pass: circle i (p, whose centre the caller holds in (px, py),
// radius pr, weight pw) and circle j (q), e2 = ‖q − (px, py)‖², reach = pr + q.r; corrected if
// they overlap. A miss leaves the chain of dependent pairs (the mask of masked_factor would
// keep it in it); measured 40 against 65 ns per circle per pass on a settled pile.
// kOverRelax: the push RelaxBodies::omega times over (the separation before the first step);
// its own instance, so that a step's chain of pairs holds no multiply for it.
template <bool kOverRelax = false>
inline void gauss_seidel_pair(RelaxBodies& b, std::size_t i, Body& p, double& px, double& py, double pr, double pw,
                              std::size_t j, Body& q, double e2, double reach) {
    if (!(e2 < reach * reach)) return;
    double dx, dy, f;
    if constexpr (!kOverRelax) {
        // The pair overlaps, so masked_factor's mask is 1 wherever it can move; and where
        // 1/(w₁ + w₂) is exact, w₁/(w₁ + w₂) and w₂/(w₁ + w₂) are exact too. Each circle's
        // factor is then one product, worked out beside the chain: the same bits as
        // apply_pair's w · (mask · share · 1/(w₁ + w₂)), with two multiplies fewer on the chain
        // of dependent pairs (pile_20k, 300 frames, 1 thread, 3 alternating runs: 0.97x the
        // time at the scene's 8 x 1, 0.955x at 2 substeps x 3 passes; writing the equal
        // split's push as s · (½d) on top of this: 0.985x and 0.973x).
        const double wsum = pw + q.w;
        double inv;
        if (e2 != 0.0 && wsum > 0.0 && exact_reciprocal(wsum, inv)) [[likely]] {
            dx = q.x - px, dy = q.y - py;
            const double share = overlap_share(e2, reach), fp = share * (pw * inv), fq = share * (-q.w * inv);
            apply_moves(b, p, px, py, q, fp * dx, fp * dy, fq * dx, fq * dy);
            return;
        }
    }
    if (!masked_factor(px, py, pr, pw, q, dx, dy, f)) [[unlikely]] { // coincident: the exact path
        p.x = px, p.y = py;
        push_pair(b, i, j);
        px = p.x, py = p.y;
        return;
    }
    if constexpr (kOverRelax) f *= b.omega;
    apply_pair(b, p, px, py, q, dx, dy, f);
}

// Gauss–Seidel over one row: each pair once, the cell's own pairs then the forward
// neighbours (x+1, y), (x-1, y+1), (x, y+1), (x+1, y+1). Touches rows y and y+1 only.
// Both circles of a pair move at once, so the next pair sees where they went: in a dense
// pile that settles far better than summing a circle's corrections first (measured on
// pile_5k: 89 J of residual kinetic energy at 10 s against 5100 J).
// kList: each pair closer than (r₁ + r₂)(1 + kContactTolerance + kContactListMargin) goes on
// `listed`, in this order, for the velocity pass. `listed` is used as a buffer: its first
// `count` pairs are the list, and it grows before each circle to hold all of the circle's
// candidates, so that every candidate is written and the count steps by the test, with no
// branch and no capacity check on the chain of pairs (against a push_back, medians of 8
// alternating runs of pile_20k, 200 frames, 1 thread: 0.96x the time).
template <bool kList, bool kOverRelax = false>
void gauss_seidel_row(const UniformGrid& g, RelaxBodies& b, int cy, std::vector<BodyPair>* listed, std::size_t* count) {
    const auto start = g.cell_start();
    const int nx = g.nx(), ny = g.ny();
    BodyPair* out = nullptr;
    std::size_t n = 0;
    if constexpr (kList) out = listed->data(), n = *count;
    for (int cx = 0; cx < nx; ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
        for (std::size_t i = start[c]; i < start[c + 1]; ++i) {
            // Circle i's centre is held in registers over its pairs and stored after them: no
            // candidate is i itself, and the compiler, which cannot know that, would otherwise
            // store and load it again between every two pairs, on the chain of dependent pairs.
            // The rare paths that move it in memory (coincident centres, a wall) store it first
            // and load it after.
            Body& p = b.body[i];
            double px = p.x, py = p.y;
            const double pr = p.r, pw = p.w;
            auto visit = [&](std::size_t j) {
                Body& q = b.body[j];
                const double ex = q.x - px, ey = q.y - py, reach = pr + q.r, e2 = ex * ex + ey * ey;
                if constexpr (kList) {
                    const double near = reach * (1.0 + kContactTolerance + kContactListMargin);
                    out[n] = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)};
                    n += e2 < near * near;
                }
                gauss_seidel_pair<kOverRelax>(b, i, p, px, py, pr, pw, j, q, e2, reach);
            };
            // The rest of this cell and the next one in the row are contiguous.
            const std::size_t same_hi = start[c + (cx + 1 < nx ? 2 : 1)];
            std::size_t lo = 0, hi = 0;
            if (cy + 1 < ny) {
                const std::size_t row = static_cast<std::size_t>(cy + 1) * nx;
                lo = start[row + std::max(cx - 1, 0)];
                hi = start[row + std::min(cx + 1, nx - 1) + 1];
            }
            if constexpr (kList) {
                const std::size_t need = n + (same_hi - i - 1) + (hi - lo);
                if (need > listed->size()) [[unlikely]] {
                    listed->resize(2 * need);
                    out = listed->data();
                }
            }
            for (std::size_t j = i + 1; j < same_hi; ++j) visit(j);
            for (std::size_t j = lo; j < hi; ++j) visit(j);
            p.x = px, p.y = py;
        }
    }
    if constexpr (kList) *count = n;
}

} // namespace

bool moving_circles_cannot_fit(std::span<const double> radius, std::span<const std::uint8_t> fixed, double width,
                               double height) {
    double area = 0.0, r0 = -1.0;
    bool equal = true;
    for (std::size_t i = 0; i < radius.size(); ++i) {
        if (fixed[i]) continue; // static circles may overlap each other by design: left out, so never counted twice
        area += std::numbers::pi * radius[i] * radius[i];
        if (r0 < 0.0) r0 = radius[i];
        equal = equal && radius[i] == r0;
    }
    const double densest = equal ? kHexagonalPacking : 1.0;
    return area > densest * width * height;
}

void coincident_direction(std::uint32_t lo, std::uint32_t hi, double& ux, double& uy) {
    Rng rng((static_cast<std::uint64_t>(lo) << 32) | hi);
    const double angle = 2.0 * std::numbers::pi * rng.uniform();
    ux = std::cos(angle);
    uy = std::sin(angle);
}

void relax_pass(RelaxMode mode, const UniformGrid& g, RelaxBodies& b, ThreadPool& pool, ContactLists* listed) {
    if (mode == RelaxMode::jacobi) {
        const std::vector<int> blocks = row_blocks(g, 0, 1, pool);
        b.dx.resize(b.size());
        b.dy.resize(b.size());
        pool.run(blocks.size() / 2,
                 [&](std::size_t t) { with_kernels([&] { jacobi_rows(g, b, blocks[2 * t], blocks[2 * t + 1]); }); });
        const std::size_t n = b.size(),
                          tasks = std::min<std::size_t>(pool.threads(), std::max<std::size_t>(1, n / kChunkGrain));
        pool.run(tasks, [&](std::size_t t) {
            for (std::size_t k = t * n / tasks; k < (t + 1) * n / tasks; ++k) {
                b.body[k].x += b.omega * b.dx[k]; // ω = 1 (every step) gives the same bits
                b.body[k].y += b.omega * b.dy[k];
            }
        });
        if (b.walls) clamp_to_window(b, b.width, b.height, pool);
        return;
    }
    // Even rows, then odd rows: rows of one parity touch disjoint row pairs (y, y+1). With the
    // walls, the odd rows' tasks clamp as they go: once odd row y is done, no pair of the pass
    // moves rows y and y + 1 again (row 0 no odd row moves), so clamping them there gives
    // clamp_to_window's result after the pass, while the task has them in its cache (on 2
    // threads the separate clamp read rows the other core had just written: 9.5 % of pile_20k's
    // time against 4.5 % on 1 thread).
    if (b.walls) b.touching_wall.resize(b.size());
    auto rows = [&](int parity, int y0, int y1, auto&& row) {
        const bool clamp = b.walls && parity == 1;
        if (clamp && y0 == 1 && y0 < y1) clamp_rows(g, b, 0, 1);
        for (int y = y0; y < y1; y += 2) {
            row(y);
            if (clamp) clamp_rows(g, b, y, y + 2);
        }
    };
    const bool over_relaxed = b.omega != 1.0;
    for (int parity = 0; parity < 2; ++parity) {
        static const char sites[2] = {};
        std::vector<std::size_t> sizes;
        const std::vector<int> blocks = row_blocks(g, parity, 2, pool, &sites[parity], &sizes);
        if (!listed) {
            pool.run_parts(&sites[parity], sizes, [&](std::size_t t) {
                with_kernels([&] {
                    rows(parity, blocks[2 * t], blocks[2 * t + 1], [&](int y) {
                        if (over_relaxed)
                            gauss_seidel_row<false, true>(g, b, y, nullptr, nullptr);
                        else
                            gauss_seidel_row<false>(g, b, y, nullptr, nullptr);
                    });
                });
            });
            continue;
        }
        std::vector<std::vector<BodyPair>>& lists = listed->parity[parity];
        std::vector<std::vector<std::uint32_t>>& row_ends = listed->row_ends[parity];
        lists.resize(blocks.size() / 2);
        row_ends.resize(blocks.size() / 2);
        pool.run_parts(&sites[parity], sizes, [&](std::size_t t) {
            // Filled on this thread's stack and moved back: the lists' own records share cache
            // lines between tasks, and writing to each would bounce them between cores
            // (pile_5k, 2 threads: 1.09x the time of the grid's walk that way, 0.98x this way).
            std::vector<BodyPair> list = std::move(lists[t]);
            list.resize(list.capacity()); // a buffer again (see gauss_seidel_row)
            std::vector<std::uint32_t> ends = std::move(row_ends[t]);
            ends.clear();
            std::size_t count = 0;
            with_kernels([&] {
                rows(parity, blocks[2 * t], blocks[2 * t + 1], [&](int y) {
                    if (over_relaxed)
                        gauss_seidel_row<true, true>(g, b, y, &list, &count);
                    else
                        gauss_seidel_row<true>(g, b, y, &list, &count);
                    ends.push_back(static_cast<std::uint32_t>(count));
                });
            });
            list.resize(count);
            lists[t] = std::move(list);
            row_ends[t] = std::move(ends);
        });
    }
    if (b.walls && g.ny() == 1) clamp_rows(g, b, 0, 1); // one row: no odd row clamped it
}

void relax_pass_listed(RelaxBodies& b, const ContactLists& listed, ThreadPool& pool) {
    for (int parity = 0; parity < 2; ++parity) {
        const std::vector<std::vector<BodyPair>>& lists = listed.parity[parity];
        pool.run(lists.size(), [&](std::size_t t) {
            with_kernels([&] {
                const std::vector<BodyPair>& list = lists[t];
                if (list.empty()) return;
                // A run of pairs with one first circle holds its centre in registers, as
                // gauss_seidel_row does (no pair's second circle is its first). Loading and
                // storing it at every pair instead: 1.03-1.06x the time (pile_20k at 2 substeps
                // x 3 passes, 300 frames, 1 thread, 3 alternating runs).
                std::uint32_t i = list[0].i;
                Body* p = &b.body[i];
                double px = p->x, py = p->y, pr = p->r, pw = p->w;
                for (const BodyPair& k : list) {
                    if (k.i != i) {
                        p->x = px, p->y = py;
                        i = k.i;
                        p = &b.body[i];
                        px = p->x, py = p->y, pr = p->r, pw = p->w;
                    }
                    Body& q = b.body[k.j];
                    const double ex = q.x - px, ey = q.y - py;
                    gauss_seidel_pair(b, i, *p, px, py, pr, pw, k.j, q, ex * ex + ey * ey, pr + q.r);
                }
                p->x = px, p->y = py;
            });
        });
    }
    // The clamp the grid pass ends with (it clamps its odd rows as it goes). The pushes stop at
    // the walls (apply_pair), so it rarely moves a circle, but it also flags those left
    // touching a wall for the velocity pass.
    if (b.walls) clamp_to_window(b, b.width, b.height, pool);
}

void relax_pass_all_pairs(RelaxMode mode, RelaxBodies& b) {
    const std::size_t n = b.size();
    if (mode == RelaxMode::gauss_seidel) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) push_pair(b, i, j);
        return;
    }
    std::vector<double> sx(n, 0.0), sy(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double wi = b.body[i].w;
        if (wi <= 0.0) continue;
        for (std::size_t j = 0; j < n; ++j) {
            double dx, dy, f;
            if (j == i || !correction(b, i, j, dx, dy, f)) continue;
            sx[i] += wi * f * dx;
            sy[i] += wi * f * dy;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        b.body[i].x += sx[i];
        b.body[i].y += sy[i];
    }
}

void clamp_to_window(RelaxBodies& b, double width, double height, ThreadPool& pool) {
    const std::size_t n = b.size();
    const std::size_t tasks = std::min<std::size_t>(std::max<std::size_t>(1, n / kChunkGrain), pool.threads());
    b.touching_wall.resize(n);
    Body* const body = b.body.data();
    std::uint8_t* const touching = b.touching_wall.data();
    pool.run(tasks, [=](std::size_t t) {
        with_kernels([=] { clamp_range(body, touching, t * n / tasks, (t + 1) * n / tasks, width, height); });
    });
}

namespace {
// Every pair the grid can hold once: own cell (j > i) and the forward neighbours.
template <class Fn>
void for_each_candidate_pair(const UniformGrid& g, Fn&& fn) {
    const auto start = g.cell_start();
    const int nx = g.nx(), ny = g.ny();
    for (int cy = 0; cy < ny; ++cy)
        for (int cx = 0; cx < nx; ++cx) {
            const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
            for (std::size_t i = start[c]; i < start[c + 1]; ++i) {
                const std::size_t same_hi = start[c + (cx + 1 < nx ? 2 : 1)];
                for (std::size_t j = i + 1; j < same_hi; ++j) fn(i, j);
                if (cy + 1 < ny) {
                    const std::size_t row = static_cast<std::size_t>(cy + 1) * nx;
                    for (std::size_t j = start[row + std::max(cx - 1, 0)];
                         j < start[row + std::min(cx + 1, nx - 1) + 1]; ++j)
                        fn(i, j);
                }
            }
        }
}

bool overlaps(const RelaxBodies& b, std::size_t i, std::size_t j) {
    const Body& p = b.body[i];
    const Body& q = b.body[j];
    const double dx = q.x - p.x, dy = q.y - p.y, reach = p.r + q.r;
    return dx * dx + dy * dy < reach * reach;
}

void add_stats(const RelaxBodies& b, std::size_t i, std::size_t j, OverlapStats& s, double& sum, double& sum_frac) {
    const Body& p = b.body[i];
    const Body& q = b.body[j];
    if (p.w == 0.0 && q.w == 0.0) return; // two static circles: scenery, not a contact
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double reach = p.r + q.r;
    const double dist = std::sqrt(dx * dx + dy * dy);
    if (dist < reach * (1.0 + 1e-3)) ++s.contacts;
    if (dist >= reach) return;
    const double depth = reach - dist, frac = depth / std::min(p.r, q.r);
    ++s.overlapping;
    sum += depth;
    sum_frac += frac;
    s.max_overlap = std::max(s.max_overlap, depth);
    s.max_overlap_fraction = std::max(s.max_overlap_fraction, frac);
}
} // namespace

OverlapStats overlap_stats(const UniformGrid& g, const RelaxBodies& b) {
    OverlapStats s;
    double sum = 0.0, sum_frac = 0.0;
    for_each_candidate_pair(g, [&](std::size_t i, std::size_t j) { add_stats(b, i, j, s, sum, sum_frac); });
    if (s.overlapping > 0) {
        s.mean_overlap = sum / static_cast<double>(s.overlapping);
        s.mean_overlap_fraction = sum_frac / static_cast<double>(s.overlapping);
    }
    return s;
}

OverlapStats overlap_stats_of(std::span<const double> xy, std::span<const double> radius,
                              std::span<const std::uint8_t> fixed, ThreadPool* pool) {
    double max_diameter = 0.0;
    for (double r : radius) max_diameter = std::max(max_diameter, 2.0 * r);
    UniformGrid grid;
    grid.build(xy, max_diameter, pool);
    RelaxBodies b;
    b.body.reserve(radius.size());
    b.id.reserve(radius.size());
    for (std::uint32_t i : grid.order()) {
        b.body.push_back({xy[2 * i], xy[2 * i + 1], radius[i], fixed[i] ? 0.0 : 1.0}); // w: only static or not
        b.id.push_back(i);
    }
    return overlap_stats(grid, b);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs(const UniformGrid& g, const RelaxBodies& b) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for_each_candidate_pair(g, [&](std::size_t i, std::size_t j) {
        if (overlaps(b, i, j)) out.emplace_back(std::min(b.id[i], b.id[j]), std::max(b.id[i], b.id[j]));
    });
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs_all(const RelaxBodies& b) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::size_t i = 0; i < b.size(); ++i)
        for (std::size_t j = i + 1; j < b.size(); ++j)
            if (overlaps(b, i, j)) out.emplace_back(std::min(b.id[i], b.id[j]), std::max(b.id[i], b.id[j]));
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace vbx
