#include "contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "constants.h"
#include "kernels.h"

namespace vbx {

namespace {

// The change of normal velocity vₙ a contact makes, from its approach ṽₙ (see contact.h): an
// approaching contact leaves −e ṽₙ (or 0 below the threshold); one that was not approaching
// keeps at most ṽₙ (the push's extra speed is taken back) and is not pushed (pushing such
// contacts apart at the velocity level made piles jitter: pile_400 kept 0.33 J at 20 s
// against 3.5e-4 J without).
inline double normal_change(double vn, double approach, double e, double threshold) {
    if (approach < 0.0) return (approach < -threshold ? -e * approach : 0.0) - vn;
    return vn > approach ? approach - vn : 0.0;
}

// A contact bounces when it has restitution and approached faster than the threshold.
inline bool is_bounce(double approach, double e, double threshold) { return e > 0.0 && approach < -threshold; }

// normal_change at e = 0, bit for bit, without a branch on which case the contact is in (in a
// dense pile that is a coin flip, and a mispredicted branch sits on the chain of dependent
// pairs): −vₙ when approaching, else −vₙ + min(ṽₙ, vₙ) = min(ṽₙ − vₙ, 0). Measured on pile_20k,
// 200 frames, 1 thread, 8 runs each, alternating: 8.8 against 10.1 ms/frame with the branch.
inline double inelastic_change(double vn, double approach) {
    const double keep = approach >= 0.0 ? 1.0 : 0.0;
    return -vn + keep * std::min(approach, vn);
}

// Friction's velocity change along t: removes the tangential relative speed vt, at most
// μ × the normal velocity change (Coulomb, in impulses per unit effective mass).
inline double friction_change(double vt, double mu, double normal_change) {
    const double limit = mu * (normal_change > 0.0 ? normal_change : 0.0);
    return std::clamp(-vt, -limit, limit);
}

// A pair's contact test: ‖d‖² against the square of (r₁ + r₂)(1 + kContactTolerance).
inline bool in_contact(const Body& P, const Body& Q, double d2) {
    const double reach = (P.r + Q.r) * (1.0 + kContactTolerance);
    return d2 < reach * reach;
}

// A contact's normal velocity set from its approach at e = 0 (inelastic_change), the change
// shared by sᵢ and sⱼ along n; circle i's velocity is (avx, avy), c is circle j's motion. The
// first sweep (inelastic_pair) and the later ones (solve_rows) make the same change.
inline void inelastic_normal(double nx, double ny, double an, double si, double sj, double& avx, double& avy,
                             Motion& c) {
    const double vn = nx * (c.vx - avx) + ny * (c.vy - avy);
    const double dvn = inelastic_change(vn, an);
    avx -= si * dvn * nx, avy -= si * dvn * ny;
    c.vx += sj * dvn * nx, c.vy += sj * dvn * ny;
}

/// One pair at e = μ = 0: i and j in contact after the position passes get their normal
/// relative velocity set from their approach (inelastic_change), and the pair goes on `rows`
/// for the later sweeps. Circle i's velocity is (avx, avy), given apart from its Motion so that
/// a caller can hold it in registers over a run of i's pairs (with_first_held).
inline void inelastic_pair(const RelaxBodies& b, std::vector<Motion>& m, std::uint32_t i, std::uint32_t j, double& avx,
                           double& avy, std::vector<ContactRow>* rows) {
    const Body& P = b.body[i];
    const Body& Q = b.body[j];
    const double dx = Q.x - P.x, dy = Q.y - P.y;
    const double d2 = dx * dx + dy * dy;
    const double wsum = P.w + Q.w;
    if (!in_contact(P, Q, d2) || d2 == 0.0 || !(wsum > 0.0)) return;
    const double inv_d = 1.0 / std::sqrt(d2), nx = dx * inv_d, ny = dy * inv_d;
    const Motion& a = m[i];
    Motion& c = m[j];
    const double an = nx * (c.ax - a.ax) + ny * (c.ay - a.ay);
    const double si = P.w / wsum, sj = Q.w / wsum; // as shares() works them out for the later sweeps
    inelastic_normal(nx, ny, an, si, sj, avx, avy, c);
    if (rows) rows->push_back({i, j, nx, ny, an});
}

/// One pair with material: i and j in contact after the position passes (or that bounced in
/// them) get their normal and tangential relative velocity set.
inline void material_pair(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, std::size_t i, std::size_t j,
                          std::vector<BodyPair>* bounces, std::vector<ContactRow>* rows) {
    Body& P = b.body[i];
    Body& Q = b.body[j];
    const double dx = Q.x - P.x, dy = Q.y - P.y;
    const double d2 = dx * dx + dy * dy;
    const double wsum = P.w + Q.w;
    const bool touching = in_contact(P, Q, d2);
    // Apart now but overlapping before the position passes: a later push in the pass moved
    // one of them on (the cue ball meeting two balls at once). A bounce is still a bounce.
    if (!touching) {
        const double* s = p.start;
        const double sx = s[2 * j] - s[2 * i], sy = s[2 * j + 1] - s[2 * i + 1], touch = P.r + Q.r;
        if (!(sx * sx + sy * sy < touch * touch)) return;
    }
    if (d2 == 0.0 || !(wsum > 0.0)) return;
    const double inv_d = 1.0 / std::sqrt(d2), nx = dx * inv_d, ny = dy * inv_d;
    Motion& a = m[i];
    Motion& c = m[j];
    const double vn = nx * (c.vx - a.vx) + ny * (c.vy - a.vy);
    const double an = nx * (c.ax - a.ax) + ny * (c.ay - a.ay);
    const Material& mi = (*p.material)[i];
    const Material& mj = (*p.material)[j];
    const double e = std::max(mi.e, mj.e);
    const bool bounce = is_bounce(an, e, p.threshold);
    if (!touching && !bounce) return; // apart, and no bounce
    const double mu = std::sqrt(mi.mu * mj.mu);
    const double dvn = normal_change(vn, an, e, p.threshold);
    const double si = P.w / wsum, sj = Q.w / wsum; // as shares() works them out for the later sweeps
    a.vx -= si * dvn * nx, a.vy -= si * dvn * ny;
    c.vx += sj * dvn * nx, c.vy += sj * dvn * ny;
    // Solved again in the later sweeps, unless it bounced (settle_bounces has the last word
    // on a bounced pair's velocities).
    if (rows && !bounce) rows->push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), nx, ny, an});
    // A bounce is a collision of its own: the contacts met after it in this pass see the
    // approach it leaves (pairwise collisions one after the other, each keeping energy at
    // e = 1), and the pair goes on the list whose pushes are taken back in full.
    if (bounce) {
        const double da = -(1.0 + e) * an;
        a.ax -= si * da * nx, a.ay -= si * da * ny;
        c.ax += sj * da * nx, c.ay += sj * da * ny;
        bounces->push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
    if (mu > 0.0) {
        // Coulomb: the tangential relative speed goes, up to μ times the normal change,
        // target − ṽₙ (at a bounce (1 + e)|ṽₙ|). A bounced pair leaves with ṽ's relative
        // velocity and its cluster's common push (settle_bounces), so its friction acts on
        // ṽ's tangential speed and goes into ṽ as the bounce's impulse did; it goes into v
        // as well, which leaves the push v − ṽ as it was.
        const double tx = -ny, ty = nx;
        const double vt = bounce ? tx * (c.ax - a.ax) + ty * (c.ay - a.ay) : tx * (c.vx - a.vx) + ty * (c.vy - a.vy);
        const double dvt = friction_change(vt, mu, vn + dvn - an);
        a.vx -= si * dvt * tx, a.vy -= si * dvt * ty;
        c.vx += sj * dvt * tx, c.vy += sj * dvt * ty;
        if (bounce) {
            a.ax -= si * dvt * tx, a.ay -= si * dvt * ty;
            c.ax += sj * dvt * tx, c.ay += sj * dvt * ty;
        }
        // The step's slide goes with the speed friction took (see contact_wall).
        const double hx = p.h * dvt * tx, hy = p.h * dvt * ty;
        P.x -= si * hx, P.y -= si * hy;
        Q.x += sj * hx, Q.y += sj * hy;
    }
}

/// One pair: i and j in contact after the position passes get their normal (and, with
/// material, tangential) relative velocity set. `Material` false: e = μ = 0 for every circle.
template <bool kMaterial>
inline void contact_pair(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, std::size_t i, std::size_t j,
                         std::vector<BodyPair>* bounces, std::vector<ContactRow>* rows) {
    if constexpr (kMaterial) {
        material_pair(b, m, p, i, j, bounces, rows);
    } else {
        Motion& a = m[i];
        inelastic_pair(b, m, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), a.vx, a.vy, rows);
    }
}

// A contact's shares of a velocity change, sᵢ = wᵢ/(wᵢ + wⱼ) and sⱼ, as contact_pair has them.
inline void shares(const RelaxBodies& b, const ContactRow& r, double& si, double& sj) {
    const double wi = b.body[r.i].w, wj = b.body[r.j].w, wsum = wi + wj;
    si = wi / wsum, sj = wj / wsum;
}

// Pairs (or rows) in the position pass's order, fn(pair, vx, vy) for each, with the velocity
// (vx, vy) of a run's common first circle held in registers: a circle's pairs follow each
// other, and storing and loading its velocity between two of them sits on the chain of
// dependent pairs. No pair's second circle is the first, so the held velocity is never read
// from memory stale.
template <class Pair, class Fn>
inline void with_first_held(std::vector<Motion>& m, std::span<const Pair> pairs, Fn&& fn) {
    if (pairs.empty()) return;
    std::uint32_t held = pairs[0].i;
    double avx = m[held].vx, avy = m[held].vy;
    for (const Pair& q : pairs) {
        if (q.i != held) {
            m[held].vx = avx, m[held].vy = avy;
            held = q.i;
            avx = m[held].vx, avy = m[held].vy;
        }
        fn(q, avx, avy);
    }
    m[held].vx = avx, m[held].vy = avy;
}

// A later sweep over a list of contacts: each one's normal velocity set again from its
// approach, as the first sweep set it (a bounced pair is not among the rows, so e plays no
// part).
inline void solve_rows(const RelaxBodies& b, std::vector<Motion>& m, const std::vector<ContactRow>& rows) {
    with_first_held(m, std::span(rows), [&](const ContactRow& r, double& avx, double& avy) {
        double si, sj;
        shares(b, r, si, sj);
        inelastic_normal(r.nx, r.ny, r.an, si, sj, avx, avy, m[r.j]);
    });
}

// The first sweep at e = μ = 0 over pairs in contact (inelastic_pair), with the first
// circle's velocity held (with_first_held).
inline void inelastic_pairs(const RelaxBodies& b, std::vector<Motion>& m, std::span<const BodyPair> pairs,
                            std::vector<ContactRow>* rows) {
    with_first_held(
        m, pairs, [&](const BodyPair& q, double& avx, double& avy) { inelastic_pair(b, m, q.i, q.j, avx, avy, rows); });
}

// One wall: the circle touches it when within kContactTolerance of its radius; n points into
// the window. The wall does not move: the circle takes the whole change.
// A bounce (e > 0, approach past the threshold) also mirrors the position: the circle would
// have met the wall inside the step and come back e × the depth it was predicted to reach;
// ending the step at the wall instead loses m g v h per bounce (2 % over ten 5 m bounces at
// 16 substeps). `h` = 0 (the second wall pass) leaves positions alone.
template <bool kMaterial>
inline bool contact_wall(Body& c, Motion& v, double gap, double gap_before, double nx, double ny, double e, double mu,
                         double threshold, double h) {
    const bool touching = gap < c.r * kContactTolerance;
    if constexpr (!kMaterial)
        if (!touching) return false;
    const double vn = nx * v.vx + ny * v.vy, an = nx * v.ax + ny * v.ay;
    // Apart, but inside the wall before the position passes moved it away: a bounce still counts.
    if constexpr (kMaterial)
        if (!touching && !(gap_before < 0.0 && is_bounce(an, e, threshold))) return false;
    const double dvn = normal_change(vn, an, e, threshold);
    v.vx += dvn * nx, v.vy += dvn * ny;
    if (is_bounce(an, e, threshold) && h > 0.0) {
        const double predicted_gap = gap - (vn - an) * h; // before the position passes moved it by (v − ṽ)h
        if (predicted_gap < 0.0) c.x -= e * predicted_gap * nx, c.y -= e * predicted_gap * ny;
        // A bounce off a wall is a collision of its own, as a pair's is: ṽ takes the impulse
        // −(1 + e)ṽₙ, so the pairs met after it, and the bounce settling (which leaves a circle
        // with ṽ and its cluster's push), keep it. Without this the settling took the wall's
        // bounce back and the second wall pass made it again from the stale ṽ: 20 elastic balls
        // in a column went from 2.4 kJ to 190 kJ in 10 s, and pile_5k at e = 1 rose 13 %.
        const double da = -(1.0 + e) * an;
        v.ax += da * nx, v.ay += da * ny;
    }
    if constexpr (kMaterial) {
        if (mu > 0.0) {
            const double tx = -ny, ty = nx;
            const double dvt = friction_change(tx * v.vx + ty * v.vy, mu, vn + dvn - an);
            v.vx += dvt * tx, v.vy += dvt * ty;
            // The step already moved the circle along the wall by h times the speed friction
            // has just taken away; take that slide back as well (the step's position then
            // moves with the velocity after friction, as in symplectic Euler). Without it a
            // circle held by static friction on a slope crept at g sin θ h: 2.1 cm in 3 s on a
            // 20° slope with μ = 0.5 at 8 substeps.
            c.x += h * dvt * tx, c.y += h * dvt * ty;
        }
    }
    return true;
}

// One circle against the four walls; returns whether any acted on it.
template <bool kMaterial, bool kFriction>
bool circle_walls(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, std::size_t k) {
    Body& c = b.body[k];
    double e = p.wall_e, mu = p.wall_mu;
    if constexpr (kMaterial) {
        e = std::max(e, (*p.material)[k].e);
        mu = kFriction ? std::sqrt(mu * (*p.material)[k].mu) : 0.0;
    }
    const double h = kFriction ? p.h : 0.0; // positions mirrored in the first wall pass only
    // Gaps before the position passes (a bounce off a wall the passes moved it away from);
    // without material there is no bounce, and they are not looked at.
    double before[4] = {0.0, 0.0, 0.0, 0.0};
    if constexpr (kMaterial) {
        const double sx = p.start[2 * k], sy = p.start[2 * k + 1];
        before[0] = sx - c.r, before[1] = b.width - c.r - sx;
        before[2] = sy - c.r, before[3] = b.height - c.r - sy;
    }
    bool met = contact_wall<kMaterial>(c, m[k], c.x - c.r, before[0], 1.0, 0.0, e, mu, p.threshold, h);
    met |= contact_wall<kMaterial>(c, m[k], b.width - c.r - c.x, before[1], -1.0, 0.0, e, mu, p.threshold, h);
    met |= contact_wall<kMaterial>(c, m[k], c.y - c.r, before[2], 0.0, 1.0, e, mu, p.threshold, h);
    met |= contact_wall<kMaterial>(c, m[k], b.height - c.r - c.y, before[3], 0.0, -1.0, e, mu, p.threshold, h);
    // A bounce's mirrored position, or a slide that friction took back (here or at a pair, before
    // the second wall pass), never leaves the window: in a window little wider than the circle,
    // the depth mirrored off one wall can be more than the room to the other (a ball 3 m across
    // in a 3.2 m column ended 1.7 m past the far wall). It stops at that wall, as the clamp stops
    // a push, and ends the step inside the window. A circle inside is left as it is.
    if constexpr (kMaterial)
        if (met) keep_in_window(c, b.width, b.height);
    return met;
}

// kMaterial: restitution and friction as given; the second wall pass (after the pairs) runs
// with kFriction false, since the wall's load was already used for friction (and the bounce's
// position mirrored) in the first. Without material only the circles the clamp left touching
// a wall (b.touching_wall) can meet one, and only they are visited: the same result, bit for bit.
template <bool kMaterial, bool kFriction = kMaterial>
void walls(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, ThreadPool& pool) {
    const std::size_t n = b.size();
    const std::size_t tasks = std::min<std::size_t>(std::max<std::size_t>(1, n / kChunkGrain), pool.threads());
    if constexpr (!kMaterial) {
        static const char site = 0;
        pool.run_split(&site, n / 8, tasks, [&](std::size_t t, std::size_t begin, std::size_t end) {
            with_kernels([&] { // in words of eight flags; the last part takes the rest
                for_each_touching_wall(b, 8 * begin, t + 1 == tasks ? n : 8 * end,
                                       [&](std::size_t k) { circle_walls<false, false>(b, m, p, k); });
            });
        });
        return;
    }
    pool.run(tasks, [&](std::size_t t) {
        with_kernels([&] {
            const std::size_t end = (t + 1) * n / tasks; // held: the flag's byte store may alias n
            for (std::size_t k = t * n / tasks; k < end; ++k) {
                if (b.body[k].w <= 0.0) continue;
                const bool met = circle_walls<kMaterial, kFriction>(b, m, p, k);
                if constexpr (kMaterial && kFriction) p.at_wall[k] = met;
            }
        });
    });
}

// The pairs of one grid row, in the Gauss–Seidel relaxation's order: the cell's own pairs and
// the forward neighbours (x+1, y), (x-1, y+1), (x, y+1), (x+1, y+1). Touches rows y and y+1.
template <bool kMaterial>
void pairs_in_row(const UniformGrid& g, RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, int cy,
                  std::vector<BodyPair>* bounces, std::vector<ContactRow>* rows) {
    const auto start = g.cell_start();
    const int nx = g.nx(), ny = g.ny();
    for (int cx = 0; cx < nx; ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
        for (std::size_t i = start[c]; i < start[c + 1]; ++i) {
            const std::size_t same_hi = start[c + (cx + 1 < nx ? 2 : 1)];
            for (std::size_t j = i + 1; j < same_hi; ++j) contact_pair<kMaterial>(b, m, p, i, j, bounces, rows);
            if (cy + 1 < ny) {
                const std::size_t row = static_cast<std::size_t>(cy + 1) * nx;
                const std::size_t lo = start[row + std::max(cx - 1, 0)];
                const std::size_t hi = start[row + std::min(cx + 1, nx - 1) + 1];
                for (std::size_t j = lo; j < hi; ++j) contact_pair<kMaterial>(b, m, p, i, j, bounces, rows);
            }
        }
    }
}

// After the pass, the pairs that bounced: one pass over several contacts of one circle (the
// cue ball meeting two balls at once) takes each push back along its own normal and so passes
// part of it on to the circle's other contacts. What is left of the push, p = v − ṽ, is taken
// back as a whole: every circle of a cluster of bounced pairs (connected through them) leaves
// with the cluster's common push, the mean of p weighted by 1/w (Σ m p / Σ m for the mass
// split), so momentum is kept. That is the limit of sweeps that each set a pair's relative
// push to 0 (each keeps Σ p/w, and the limit has one p across the cluster), reached at once:
// such sweeps leave about a quarter for three balls at 60°, but converge slowly on the
// hundreds of bounces of a dense elastic pile, where 64 left up to 0.7 % of a pair's speed.
// A cluster holding a static circle leaves with that circle's push, 0, and so does one with a
// circle a wall acted on in this step (the first wall pass): a wall is static too, and its
// contact sets the circle's normal velocity outright, so a common push would carry what it
// refused or overrode (20 elastic balls in a column rose 46 J above their 2.4 kJ start in
// 10 s with it, 140 in a box 114 J in 4 s counting only the circles touching a wall at the
// end; neither rises now). Sorted first: the same clusters and sums for any thread count.
void settle_bounces(const RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p,
                    std::vector<BodyPair>& bounces) {
    if (bounces.empty()) return;
    std::sort(bounces.begin(), bounces.end());
    std::vector<std::uint32_t> bodies;
    bodies.reserve(2 * bounces.size());
    for (const BodyPair& q : bounces) bodies.push_back(q.i), bodies.push_back(q.j);
    std::sort(bodies.begin(), bodies.end());
    bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
    const std::size_t n = bodies.size();
    auto local = [&](std::uint32_t k) {
        return static_cast<std::size_t>(std::lower_bound(bodies.begin(), bodies.end(), k) - bodies.begin());
    };
    // Clusters: union–find over the bounced pairs, each root the cluster's lowest index.
    std::vector<std::size_t> parent(n);
    for (std::size_t k = 0; k < n; ++k) parent[k] = k;
    auto find = [&](std::size_t k) {
        while (parent[k] != k) k = parent[k] = parent[parent[k]];
        return k;
    };
    for (const BodyPair& q : bounces) {
        const std::size_t ri = find(local(q.i)), rj = find(local(q.j));
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
    }
    // Each cluster's common push: Σ p/w over Σ 1/w, or 0 when a static circle or a wall holds it
    // (a static circle's push is 0: it never moves, and the pass gives it no share).
    struct Sum {
        double px = 0.0, py = 0.0, weight = 0.0;
        bool pinned = false;
    };
    std::vector<Sum> sum(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Motion& v = m[bodies[k]];
        const double w = b.body[bodies[k]].w;
        Sum& s = sum[find(k)];
        if (s.pinned) continue;
        if (!(w > 0.0) || (b.walls && p.at_wall[bodies[k]])) {
            s = {0.0, 0.0, 1.0, true};
            continue;
        }
        s.px += (v.vx - v.ax) / w, s.py += (v.vy - v.ay) / w, s.weight += 1.0 / w;
    }
    for (std::size_t k = 0; k < n; ++k) {
        Motion& v = m[bodies[k]];
        if (!(b.body[bodies[k]].w > 0.0)) continue;
        const Sum& s = sum[find(k)];
        v.vx = v.ax + s.px / s.weight, v.vy = v.ay + s.py / s.weight;
    }
    bounces.clear();
}

// One task's listed pairs, in their order. Without material, the pairs still in contact are
// picked out first without a branch (in a dense pile a third or more end the position pass
// apart, a coin flip that would sit on the chain of contacts), then solved; with material a
// pair apart now may still have bounced, and each is looked at in turn.
template <bool kMaterial>
void listed_pairs(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, std::span<const BodyPair> list,
                  std::vector<BodyPair>* bounced, std::vector<ContactRow>* rows) {
    if constexpr (kMaterial) {
        for (const BodyPair& q : list) contact_pair<true>(b, m, p, q.i, q.j, bounced, rows);
    } else {
        thread_local std::vector<BodyPair> touching; // one a worker, as long as the longest list
        touching.resize(list.size());
        std::size_t n = 0;
        for (const BodyPair& q : list) {
            const Body& P = b.body[q.i];
            const Body& Q = b.body[q.j];
            const double dx = Q.x - P.x, dy = Q.y - P.y;
            touching[n] = q;
            n += in_contact(P, Q, dx * dx + dy * dy);
        }
        inelastic_pairs(b, m, std::span<const BodyPair>(touching.data(), n), rows);
    }
}

// A run of one list's pairs, [begin, end).
struct Segment {
    std::size_t list, begin, end;
};
struct Segments {
    std::vector<Segment> segment;
    std::size_t pairs = 0;
};

// The listed pairs of one parity cut into one part a thread at row ends, by `site`'s split.
std::vector<Segments> split_lists(const std::vector<std::vector<BodyPair>>& lists,
                                  const std::vector<std::vector<std::uint32_t>>& row_ends, ThreadPool& pool,
                                  const void* site) {
    std::size_t total = 0;
    for (const auto& l : lists) total += l.size();
    const std::vector<std::size_t> targets = pool.split(site, total);
    const std::size_t parts = targets.size() - 1;
    std::vector<Segments> out(parts);
    std::size_t k = 0, seen = 0; // pairs before the current row, over all lists
    for (std::size_t t = 0; t < lists.size(); ++t) {
        std::uint32_t begin = 0;
        for (const std::uint32_t end : row_ends[t]) {
            const std::size_t row = end - begin;
            while (k + 1 < parts && seen + row / 2 >= targets[k + 1]) ++k;
            std::vector<Segment>& segs = out[k].segment;
            if (!segs.empty() && segs.back().list == t && segs.back().end == begin)
                segs.back().end = end;
            else if (row > 0)
                segs.push_back({t, begin, end});
            out[k].pairs += row;
            seen += row;
            begin = end;
        }
    }
    return out;
}

template <bool kMaterial>
void pass(const UniformGrid& g, const ContactLists* listed, RelaxBodies& b, std::vector<Motion>& m,
          const ContactParams& p, VelocityScratch& scratch, ThreadPool& pool) {
    std::vector<std::vector<BodyPair>>& bounces = scratch.bounces;
    const bool again = p.sweeps > 1;
    if (b.walls) walls<kMaterial>(b, m, p, pool);
    // Task t's pairs, `visit(list of bounced pairs, rows)`. With material, the bounced pairs are
    // gathered in a vector on the task's own stack and moved back: the per-task vectors'
    // records share cache lines, which a push_back to each would bounce between cores. The
    // rows for the later sweeps are filled the same way.
    auto with_lists = [&](int parity, std::size_t t, auto&& visit) {
        std::vector<ContactRow> rows;
        if (again) {
            rows = std::move(scratch.rows[parity][t]);
            rows.clear();
        }
        std::vector<BodyPair> bounced;
        if constexpr (kMaterial) bounced = std::move(bounces[t]);
        with_kernels([&] { visit(kMaterial ? &bounced : nullptr, again ? &rows : nullptr); });
        if constexpr (kMaterial) bounces[t] = std::move(bounced);
        if (again) scratch.rows[parity][t] = std::move(rows);
    };
    static const char sites[2] = {};
    for (int parity = 0; parity < 2; ++parity) {
        if (listed) { // the pairs the position pass listed, in its order
            const std::vector<std::vector<BodyPair>>& lists = listed->parity[parity];
            const std::vector<Segments> parts = split_lists(lists, listed->row_ends[parity], pool, &sites[parity]);
            if constexpr (kMaterial)
                if (bounces.size() < parts.size()) bounces.resize(parts.size());
            if (again) scratch.rows[parity].resize(parts.size());
            std::vector<std::size_t> sizes(parts.size());
            for (std::size_t k = 0; k < parts.size(); ++k) sizes[k] = parts[k].pairs;
            pool.run_parts(&sites[parity], sizes, [&](std::size_t k) {
                with_lists(parity, k, [&](std::vector<BodyPair>* bounced, std::vector<ContactRow>* rows) {
                    for (const Segment& s : parts[k].segment)
                        listed_pairs<kMaterial>(b, m, p, std::span(lists[s.list]).subspan(s.begin, s.end - s.begin),
                                                bounced, rows);
                });
            });
            continue;
        }
        std::vector<std::size_t> sizes;
        const std::vector<int> blocks = row_blocks(g, parity, 2, pool, &sites[parity], &sizes);
        if constexpr (kMaterial)
            if (bounces.size() < blocks.size() / 2) bounces.resize(blocks.size() / 2);
        if (again) scratch.rows[parity].resize(blocks.size() / 2);
        pool.run_parts(&sites[parity], sizes, [&](std::size_t t) {
            with_lists(parity, t, [&](std::vector<BodyPair>* bounced, std::vector<ContactRow>* rows) {
                for (int y = blocks[2 * t]; y < blocks[2 * t + 1]; y += 2)
                    pairs_in_row<kMaterial>(g, b, m, p, y, bounced, rows);
            });
        });
    }
    // The later sweeps: the same contacts in the same order (rows of one parity in
    // parallel), then the walls' normals. One sweep hands a push on by one contact; a column
    // of circles that the position pass pushed out of a deep overlap keeps most of that push
    // as speed after one sweep (docs/physics.md "Contacts").
    for (int sweep = 1; sweep < p.sweeps; ++sweep) {
        for (int parity = 0; parity < 2; ++parity) {
            const std::vector<std::vector<ContactRow>>& rows = scratch.rows[parity];
            std::vector<std::size_t> sizes(rows.size());
            for (std::size_t t = 0; t < rows.size(); ++t) sizes[t] = rows[t].size();
            pool.run_parts(nullptr, sizes, [&](std::size_t t) { with_kernels([&] { solve_rows(b, m, rows[t]); }); });
        }
        if (b.walls) walls<kMaterial, false>(b, m, p, pool);
    }
    if constexpr (kMaterial) {
        for (std::size_t t = 1; t < bounces.size(); ++t) {
            bounces[0].insert(bounces[0].end(), bounces[t].begin(), bounces[t].end());
            bounces[t].clear();
        }
        if (!bounces.empty()) settle_bounces(b, m, p, bounces[0]);
    }
    // Again after the pairs (normal only): a pair's push can send a circle back against a wall.
    if (b.walls) walls<kMaterial, false>(b, m, p, pool);
}

} // namespace

void velocity_pass(const UniformGrid& g, const ContactLists* listed, RelaxBodies& b, std::vector<Motion>& m,
                   const ContactParams& p, VelocityScratch& scratch, ThreadPool& pool) {
    if (p.material)
        pass<true>(g, listed, b, m, p, scratch, pool);
    else
        pass<false>(g, listed, b, m, p, scratch, pool);
}

void velocity_pass_all_pairs(RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, bool circles) {
    ThreadPool one(1);
    std::vector<BodyPair> bounces;
    auto run = [&](auto material) {
        constexpr bool kMaterial = decltype(material)::value;
        std::vector<ContactRow> rows;
        if (b.walls) walls<kMaterial, kMaterial>(b, m, p, one);
        for (std::size_t i = 0; circles && i < b.size(); ++i)
            for (std::size_t j = i + 1; j < b.size(); ++j)
                contact_pair<kMaterial>(b, m, p, i, j, &bounces, p.sweeps > 1 ? &rows : nullptr);
        for (int sweep = 1; sweep < p.sweeps; ++sweep) {
            solve_rows(b, m, rows);
            if (b.walls) walls<kMaterial, false>(b, m, p, one);
        }
        settle_bounces(b, m, p, bounces);
        if (b.walls) walls<kMaterial, false>(b, m, p, one);
    };
    if (p.material)
        run(std::true_type{});
    else
        run(std::false_type{});
}

} // namespace vbx
