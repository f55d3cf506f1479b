#include "impulse.h"

#include <algorithm>
#include <cmath>

#include "constants.h"

namespace vbx {

namespace {

// λ of a contact left to the velocity pass's bounce (e > 0, approaching past the threshold),
// or of a pair whose centres coincide; remembered as 0.
constexpr double kLeftAlone = -1.0;

// λ of the pair of particle ids (a, b) in the last pass, 0 if it was not listed then.
inline double remembered(const ImpulseMemory& last, std::uint32_t a, std::uint32_t b) {
    if (last.passes == 0) return 0.0;
    std::uint32_t i = last.index_of_id[a], j = last.index_of_id[b];
    if (i > j) std::swap(i, j);
    const std::uint32_t end = last.begin[i] + last.count[i];
    for (std::uint32_t f = last.begin[i]; f < end; ++f)
        if (last.partner[f] == j) return std::max(last.lambda[f], 0.0);
    return 0.0;
}

// A pair's unit normal from P to Q and its gap, at the positions the last step ended with.
// False when the centres coincide or neither circle can move.
struct Normal {
    double nx, ny, gap;
};
inline bool pair_normal(const Body& P, const Body& Q, Normal& n) {
    const double dx = Q.x - P.x, dy = Q.y - P.y, d2 = dx * dx + dy * dy;
    if (!(d2 > 0.0) || !(P.w + Q.w > 0.0)) return false;
    const double d = std::sqrt(d2), inv_d = 1.0 / d;
    n = {dx * inv_d, dy * inv_d, d - P.r - Q.r};
    return true;
}

// The least vₙ the sweep lets a contact keep (see impulse.h): 0 for one that holds a load
// (λ > 0) and touches, else −max(gap, 0)/h, closing its gap within the step.
inline double target(double lambda, double gap, double touch, double inv_h) {
    return lambda > 0.0 && gap < touch ? 0.0 : -std::max(gap, 0.0) * inv_h;
}

// λ after one sweep's update of a contact at normal velocity vn.
inline double swept(double lambda, double vn, double goal) { return std::max(lambda + goal - vn, 0.0); }

// Coulomb friction: the accumulated friction impulse `tangent` (a change of tangential
// relative velocity) that takes away vt, held within ±μλ.
inline double friction(double tangent, double vt, double mu, double lambda) {
    const double limit = mu * lambda;
    return std::clamp(tangent - vt, -limit, limit);
}

// Moves the pair's relative velocity by dv along (nx, ny), shared by the split weights.
inline void push(const Body& P, const Body& Q, Motion& a, Motion& c, double nx, double ny, double dv) {
    const double inv = 1.0 / (P.w + Q.w), si = P.w * inv, sj = Q.w * inv;
    a.vx -= si * dv * nx, a.vy -= si * dv * ny;
    c.vx += sj * dv * nx, c.vy += sj * dv * ny;
}

// Warm start of one list: each pair is recorded in `next` (its grid index and partner) and
// takes its λ of the last pass.
template <bool kMaterial>
void warm_start_pairs(const std::vector<BodyPair>& list, std::size_t base, const RelaxBodies& b, std::vector<Motion>& m,
                      const ContactParams& p, const ImpulseMemory& last, ImpulseMemory& next) {
    for (std::size_t f = 0; f < list.size(); ++f) {
        const BodyPair q = list[f];
        const std::size_t g = base + f;
        if (next.count[q.i]++ == 0) next.begin[q.i] = static_cast<std::uint32_t>(g); // a circle's pairs are consecutive
        next.partner[g] = q.j;
        next.lambda[g] = kLeftAlone;
        if constexpr (kMaterial) next.tangent[g] = 0.0;
        const Body& P = b.body[q.i];
        const Body& Q = b.body[q.j];
        Normal n;
        if (!pair_normal(P, Q, n)) continue;
        Motion& a = m[q.i];
        Motion& c = m[q.j];
        if constexpr (kMaterial) {
            const double e = std::max((*p.material)[q.i].e, (*p.material)[q.j].e);
            const double approach = n.nx * (c.ax - a.ax) + n.ny * (c.ay - a.ay);
            if (e > 0.0 && approach < -p.threshold) continue;
        }
        const double lambda = remembered(last, b.id[q.i], b.id[q.j]);
        next.lambda[g] = lambda;
        push(P, Q, a, c, n.nx, n.ny, lambda); // no branch on λ > 0: about half of a pile's are 0
    }
}

// One sweep over one list; returns the largest change of a λ.
template <bool kMaterial>
double sweep_pairs(const std::vector<BodyPair>& list, std::size_t base, const RelaxBodies& b, std::vector<Motion>& m,
                   const ContactParams& p, ImpulseMemory& next, double inv_h) {
    double change = 0.0;
    for (std::size_t f = 0; f < list.size(); ++f) {
        double& lambda = next.lambda[base + f];
        if (lambda == kLeftAlone) continue;
        const BodyPair q = list[f];
        const Body& P = b.body[q.i];
        const Body& Q = b.body[q.j];
        Normal n{};
        if (!pair_normal(P, Q, n)) continue; // not reached: the warm start left those alone
        Motion& a = m[q.i];
        Motion& c = m[q.j];
        const double vn = n.nx * (c.vx - a.vx) + n.ny * (c.vy - a.vy);
        const double next_lambda = swept(lambda, vn, target(lambda, n.gap, (P.r + Q.r) * kContactTolerance, inv_h));
        push(P, Q, a, c, n.nx, n.ny, next_lambda - lambda);
        change = std::max(change, std::abs(next_lambda - lambda));
        lambda = next_lambda;
        if constexpr (kMaterial) {
            const double mu = std::sqrt((*p.material)[q.i].mu * (*p.material)[q.j].mu);
            if (mu > 0.0) {
                const double tx = -n.ny, ty = n.nx;
                const double vt = tx * (c.vx - a.vx) + ty * (c.vy - a.vy);
                double& tangent = next.tangent[base + f];
                const double next_tangent = friction(tangent, vt, mu, lambda);
                push(P, Q, a, c, tx, ty, next_tangent - tangent);
                tangent = next_tangent;
            }
        }
    }
    return change;
}

// The walls of the circles the last clamp flagged (a pile's walls touch a few hundred of its
// circles), each wall within the contact tolerance a contact with a static body. `warm`:
// record them in `bodies` (grid indices) and warm-start them; else one sweep over `bodies`,
// returning the largest change of a λ.
template <bool kMaterial>
double wall_impulses(const RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p, const ImpulseMemory& last,
                     ImpulseMemory& next, std::vector<std::uint32_t>& bodies, double inv_h, bool warm) {
    constexpr double normals[4][2] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
    double change = 0.0;
    auto circle = [&](std::size_t k) {
        const Body& c = b.body[k];
        Motion& v = m[k];
        const std::uint32_t id = b.id[k];
        double e = p.wall_e, mu = p.wall_mu;
        if constexpr (kMaterial) e = std::max(e, (*p.material)[k].e), mu = std::sqrt(mu * (*p.material)[k].mu);
        const double gaps[4] = {c.x - c.r, b.width - c.r - c.x, c.y - c.r, b.height - c.r - c.y};
        const double touch = c.r * kContactTolerance;
        for (int w = 0; w < 4; ++w) {
            double& lambda = next.wall[4 * id + w];
            const double nx = normals[w][0], ny = normals[w][1];
            if (warm) {
                lambda = kLeftAlone;
                if constexpr (kMaterial) next.wall_tangent[4 * id + w] = 0.0;
                if (!(gaps[w] < touch)) continue;
                if (e > 0.0 && nx * v.ax + ny * v.ay < -p.threshold) continue;
                lambda = last.passes > 0 ? std::max(last.wall[4 * id + w], 0.0) : 0.0;
                v.vx += lambda * nx, v.vy += lambda * ny;
                continue;
            }
            if (lambda == kLeftAlone) continue;
            const double next_lambda = swept(lambda, nx * v.vx + ny * v.vy, target(lambda, gaps[w], touch, inv_h));
            v.vx += (next_lambda - lambda) * nx, v.vy += (next_lambda - lambda) * ny;
            change = std::max(change, std::abs(next_lambda - lambda));
            lambda = next_lambda;
            if (kMaterial && mu > 0.0) {
                const double tx = -ny, ty = nx;
                double& tangent = next.wall_tangent[4 * id + w];
                const double next_tangent = friction(tangent, tx * v.vx + ty * v.vy, mu, lambda);
                v.vx += (next_tangent - tangent) * tx, v.vy += (next_tangent - tangent) * ty;
                tangent = next_tangent;
            }
        }
    };
    if (warm) {
        next.wall_ids.clear();
        bodies.clear();
        for_each_touching_wall(b, 0, b.size(), [&](std::size_t k) {
            next.wall_ids.push_back(b.id[k]);
            bodies.push_back(static_cast<std::uint32_t>(k));
        });
    }
    for (const std::uint32_t k : bodies) circle(k);
    return change;
}

template <bool kMaterial>
void pass(const ContactLists& listed, const RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p,
          const ImpulseMemory& last, ImpulseMemory& next, ThreadPool& pool) {
    const double inv_h = 1.0 / p.h;
    // Each list's first pair in the flat arrays: parity 0's lists, then parity 1's, in order.
    std::vector<std::size_t> base[2];
    std::size_t total = 0;
    for (int parity = 0; parity < 2; ++parity)
        for (const std::vector<BodyPair>& list : listed.parity[parity])
            base[parity].push_back(total), total += list.size();
    const std::size_t n = b.size();
    next.index_of_id.resize(n);
    const std::size_t chunks = std::min<std::size_t>(pool.threads(), std::max<std::size_t>(1, n / kChunkGrain));
    pool.run(chunks, [&](std::size_t t) {
        for (std::size_t k = t * n / chunks; k < (t + 1) * n / chunks; ++k)
            next.index_of_id[b.id[k]] = static_cast<std::uint32_t>(k);
    });
    next.begin.resize(n);
    next.count.assign(n, 0);
    next.partner.resize(total);
    next.lambda.resize(total);
    if (kMaterial) next.tangent.resize(total);
    if (b.walls) {
        if (next.wall.size() != 4 * n) next.wall.assign(4 * n, 0.0);
        if (kMaterial && next.wall_tangent.size() != 4 * n) next.wall_tangent.assign(4 * n, 0.0);
        for (const std::uint32_t id : next.wall_ids) std::fill_n(next.wall.begin() + 4 * id, 4, 0.0);
    }
    next.passes = last.passes + 1;

    // Task t of each parity's lists; lists of one parity share no circle.
    std::vector<double> change(std::max(listed.parity[0].size(), listed.parity[1].size()));
    auto each_list = [&](auto&& fn) {
        for (int parity = 0; parity < 2; ++parity) {
            const std::vector<std::vector<BodyPair>>& lists = listed.parity[parity];
            pool.run(lists.size(), [&](std::size_t t) { fn(t, lists[t], base[parity][t]); });
        }
    };
    std::vector<std::uint32_t> at_walls; // the flagged circles' grid indices, from the warm start to the sweeps
    if (b.walls) wall_impulses<kMaterial>(b, m, p, last, next, at_walls, inv_h, true);
    each_list([&](std::size_t, const std::vector<BodyPair>& list, std::size_t at) {
        warm_start_pairs<kMaterial>(list, at, b, m, p, last, next);
    });
    // One sweep a step; the first two passes until no λ changes by more than kImpulseSettled.
    const int sweeps = next.passes <= 2 ? kMaxInitialImpulseSweeps : 1;
    for (int s = 0; s < sweeps; ++s) {
        double largest = b.walls ? wall_impulses<kMaterial>(b, m, p, last, next, at_walls, inv_h, false) : 0.0;
        std::fill(change.begin(), change.end(), 0.0);
        each_list([&](std::size_t t, const std::vector<BodyPair>& list, std::size_t at) {
            change[t] = std::max(change[t], sweep_pairs<kMaterial>(list, at, b, m, p, next, inv_h));
        });
        for (const double c : change) largest = std::max(largest, c);
        if (largest <= kImpulseSettled) break;
    }
}

} // namespace

void impulse_pass(const ContactLists& listed, const RelaxBodies& b, std::vector<Motion>& m, const ContactParams& p,
                  ImpulseMemory& last, ImpulseMemory& next, ThreadPool& pool) {
    if (p.material)
        pass<true>(listed, b, m, p, last, next, pool);
    else
        pass<false>(listed, b, m, p, last, next, pool);
}

} // namespace vbx
