// Relaxation passes and the window clamp, on hand-built circles: exact geometry where the
// method has it, the grid against the all-pairs oracle, and determinism across thread counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

#include "constants.h"
#include "contact.h"
#include "grid.h"
#include "relax.h"
#include "rng.h"

namespace vbx {
namespace {

RelaxBodies bodies(std::initializer_list<Body> list) {
    RelaxBodies b;
    std::uint32_t id = 0;
    for (const Body& c : list) {
        b.body.push_back(c);
        b.id.push_back(id++);
    }
    return b;
}

double distance(const Body& p, const Body& q) { return std::hypot(q.x - p.x, q.y - p.y); }

// exact_reciprocal, which the pass multiplies by in place of a division: true for powers of two
// whose reciprocal is a normal number (every 7th from 2^-1022 to 2^1022), with x · inv equal to
// x / w in every bit for 100 random x each over the whole range (subnormal and infinite
// results included); false for any other w, which it leaves alone.
TEST(Relax, ExactReciprocalGivesTheDivisionsBits) {
    Rng rng(3);
    for (int e = -1022; e <= 1022; e += 7) {
        const double w = std::ldexp(1.0, e);
        double inv = 0.0;
        ASSERT_TRUE(exact_reciprocal(w, inv)) << w;
        EXPECT_EQ(inv, std::ldexp(1.0, -e));
        for (int k = 0; k < 100; ++k) {
            const double x = (k % 2 ? -1.0 : 1.0) *
                             std::ldexp(rng.uniform(1.0, 2.0), static_cast<int>(rng.uniform(-1070.0, 1020.0)));
            ASSERT_EQ(std::bit_cast<std::uint64_t>(x * inv), std::bit_cast<std::uint64_t>(x / w)) << x << " / " << w;
        }
    }
    for (double w : {3.0, 0.3, std::nextafter(1.0, 2.0), 0.0, -2.0, -0.0, std::ldexp(1.0, 1023), std::ldexp(1.0, -1030),
                     std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
        double inv = 7.0;
        EXPECT_FALSE(exact_reciprocal(w, inv)) << w;
        EXPECT_EQ(inv, 7.0);
    }
}

// One pass on one overlapping pair leaves it exactly touching, each circle having moved half the
// overlap *away* from the other. (The slide's c₁ = c₁ - 0.5δû with δ < 0 would pull them
// together; this is the sign test.)
TEST(Relax, PairEndsExactlyTouchingMovingApart) {
    for (RelaxMode mode : {RelaxMode::jacobi, RelaxMode::gauss_seidel}) {
        RelaxBodies b = bodies({{1.0, 1.0, 0.5, 1.0}, {1.6, 1.8, 0.7, 1.0}}); // ‖d‖ = 1, overlap 0.2
        relax_pass_all_pairs(mode, b);
        // Rounding of a few operations on O(1) numbers.
        EXPECT_NEAR(distance(b.body[0], b.body[1]), 1.2, 1e-15);
        // Each moved 0.1 along û = (0.6, 0.8), away from the other.
        EXPECT_NEAR(b.body[0].x, 1.0 - 0.06, 1e-15);
        EXPECT_NEAR(b.body[0].y, 1.0 - 0.08, 1e-15);
        EXPECT_NEAR(b.body[1].x, 1.6 + 0.06, 1e-15);
        EXPECT_NEAR(b.body[1].y, 1.8 + 0.08, 1e-15);
    }
}

// Mass split: shares by inverse mass; a 1000 kg circle moves 1/1001 of the overlap.
TEST(Relax, MassSplitAndStaticCircles) {
    RelaxBodies b = bodies({{0.0, 0.0, 0.5, 1.0 / 1000.0}, {0.9, 0.0, 0.5, 1.0}}); // overlap 0.1
    relax_pass_all_pairs(RelaxMode::gauss_seidel, b);
    EXPECT_NEAR(b.body[0].x, -0.1 / 1001.0, 1e-15);
    EXPECT_NEAR(b.body[1].x, 0.9 + 0.1 * 1000.0 / 1001.0, 1e-15);
    // A static circle (w = 0) never moves; the other takes all of the overlap.
    RelaxBodies s = bodies({{0.0, 0.0, 0.5, 0.0}, {0.9, 0.0, 0.5, 1.0}});
    relax_pass_all_pairs(RelaxMode::jacobi, s);
    EXPECT_EQ(s.body[0].x, 0.0);
    EXPECT_NEAR(s.body[1].x, 1.0, 1e-15);
    // Two static circles stay where they are, overlapping.
    RelaxBodies both = bodies({{0.0, 0.0, 0.5, 0.0}, {0.5, 0.0, 0.5, 0.0}});
    relax_pass_all_pairs(RelaxMode::gauss_seidel, both);
    EXPECT_EQ(both.body[1].x, 0.5);
}

// Coincident centres separate to touching along a fixed direction, never NaN, the same on every run.
TEST(Relax, CoincidentCentresSeparateDeterministically) {
    for (RelaxMode mode : {RelaxMode::jacobi, RelaxMode::gauss_seidel}) {
        RelaxBodies a = bodies({{2.0, 2.0, 0.3, 1.0}, {2.0, 2.0, 0.2, 1.0}});
        RelaxBodies b = a;
        relax_pass_all_pairs(mode, a);
        relax_pass_all_pairs(mode, b);
        EXPECT_TRUE(std::isfinite(a.body[0].x) && std::isfinite(a.body[1].y));
        EXPECT_NEAR(distance(a.body[0], a.body[1]), 0.5, 1e-15);
        EXPECT_EQ(a.body[0].x, b.body[0].x);
        EXPECT_EQ(a.body[1].y, b.body[1].y);
    }
    // The direction depends on the pair, so 500 circles on one point spread in all directions.
    double ux, uy, vx, vy;
    coincident_direction(0, 1, ux, uy);
    coincident_direction(0, 2, vx, vy);
    EXPECT_NEAR(std::hypot(ux, uy), 1.0, 1e-15);
    EXPECT_GT(std::abs(ux * vy - uy * vx), 1e-3); // not parallel
}

// The window clamp: wholly or partly outside moves inside; wider than the window is centred;
// static circles stay.
TEST(Relax, WindowClamp) {
    ThreadPool pool(1);
    RelaxBodies b = bodies({{-3.0, 2.0, 0.4, 1.0},
                            {8.1, 5.0, 0.4, 1.0},
                            {4.0, -0.2, 0.4, 1.0},
                            {6.0, 1.0, 2.5, 1.0},
                            {-1.0, -1.0, 0.2, 0.0}});
    clamp_to_window(b, 8.0, 4.0, pool);
    EXPECT_EQ(b.body[0].x, 0.4);
    EXPECT_EQ(b.body[1].x, 7.6);
    EXPECT_EQ(b.body[1].y, 3.6);
    EXPECT_EQ(b.body[2].y, 0.4);
    EXPECT_EQ(b.body[3].x, 5.5); // 2r = 5 fits in width 8: clamped to [2.5, 5.5]
    EXPECT_EQ(b.body[3].y, 2.0); // 2r = 5 > height 4: held at the middle
    EXPECT_EQ(b.body[4].x, -1.0);
}

RelaxBodies random_bodies(std::size_t n, std::uint64_t seed, double size, double rmin, double rmax) {
    Rng rng(seed);
    RelaxBodies b;
    for (std::size_t i = 0; i < n; ++i) {
        // A few start outside the box: the grid must still find their pairs.
        b.body.push_back({rng.uniform(-0.05 * size, 1.05 * size), rng.uniform(-0.05 * size, 1.05 * size),
                          rng.uniform(rmin, rmax), i % 17 == 0 ? 0.0 : 1.0});
        b.id.push_back(static_cast<std::uint32_t>(i));
    }
    return b;
}

// Reorder bodies into the grid's order, as the World does.
RelaxBodies in_grid_order(const RelaxBodies& b, UniformGrid& grid, double max_diameter) {
    std::vector<double> xy;
    for (const Body& c : b.body) {
        xy.push_back(c.x);
        xy.push_back(c.y);
    }
    grid.build(xy, max_diameter);
    RelaxBodies out;
    for (std::uint32_t i : grid.order()) {
        out.body.push_back(b.body[i]);
        out.id.push_back(b.id[i]);
    }
    return out;
}

// The broad phase finds exactly the overlapping pairs all-pairs finds, over mixed radii.
TEST(Grid, FindsEveryOverlappingPair) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        const RelaxBodies b = random_bodies(600, seed, 20.0, 0.1, 0.6);
        UniformGrid grid;
        const RelaxBodies sorted = in_grid_order(b, grid, 1.2);
        const auto expected = overlapping_pairs_all(b);
        EXPECT_GT(expected.size(), 100u); // a real test: many pairs
        EXPECT_EQ(overlapping_pairs(grid, sorted), expected) << "seed " << seed;
    }
}

// With kept cells (UniformGrid::keep_cells), each circle stays in its last cell while within
// the margin of it, and the grid still finds exactly the overlapping pairs all-pairs finds:
// the same 600 mixed circles binned, then every one moved by up to a tenth of a cell (some
// past the margin, into a new cell), binned again, five times over. And a circle moved across
// a cell boundary by less than the margin keeps its cell, one moved past it does not.
TEST(Grid, KeptCellsStillFindEveryOverlappingPair) {
    const double margin = 0.01, diameter = 1.2;
    for (std::uint64_t seed : {1u, 2u}) {
        RelaxBodies b = random_bodies(600, seed, 20.0, 0.1, 0.6);
        UniformGrid grid;
        grid.keep_cells(margin);
        Rng rng(seed + 100);
        std::size_t kept = 0, moved_on = 0;
        for (int round = 0; round < 6; ++round) {
            if (round > 0)
                for (Body& c : b.body)
                    c.x += rng.uniform(-0.1, 0.1) * diameter, c.y += rng.uniform(-0.1, 0.1) * diameter;
            const RelaxBodies sorted = in_grid_order(b, grid, diameter);
            EXPECT_EQ(overlapping_pairs(grid, sorted), overlapping_pairs_all(b))
                << "seed " << seed << " round " << round;
            EXPECT_NEAR(grid.cell(), diameter / (1.0 - 2.0 * margin), 1e-12);
            // The cells of a few circles, from the order: whether the kept ones are kept.
            const auto start = grid.cell_start();
            std::vector<std::size_t> cell_of(b.size());
            for (std::size_t c = 0; c + 1 < start.size(); ++c)
                for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) cell_of[grid.order()[k]] = c;
            if (round == 0) continue;
            for (std::size_t i = 0; i < b.size(); ++i) {
                const double fx = (b.body[i].x - grid.origin_x()) / grid.cell();
                const double fy = (b.body[i].y - grid.origin_y()) / grid.cell();
                const std::size_t plain = static_cast<std::size_t>(std::clamp(fy, 0.0, grid.ny() - 1.0)) * grid.nx() +
                                          static_cast<std::size_t>(std::clamp(fx, 0.0, grid.nx() - 1.0));
                kept += cell_of[i] != plain;
            }
            moved_on += 1;
        }
        EXPECT_GT(kept, 0u) << "some circles just past a boundary kept their cell"; // a real test
        EXPECT_EQ(moved_on, 5u);
    }
    // One circle: 0.5 % of a cell past its cell's right boundary stays, 2 % past moves on.
    UniformGrid grid;
    grid.keep_cells(margin);
    const double cell = 1.0 / (1.0 - 2.0 * margin);
    // Circle 0 moves; 1 and 2 hold the box of the centres (and so the origin, 0) in place.
    std::vector<double> xy = {0.5 * cell, 0.5 * cell, 0.1 * cell, 0.1 * cell, 3.5 * cell, 3.5 * cell};
    grid.build(xy, 1.0);
    auto cell_x = [&](std::uint32_t id) {
        const auto start = grid.cell_start();
        for (std::size_t c = 0; c + 1 < start.size(); ++c)
            for (std::uint32_t k = start[c]; k < start[c + 1]; ++k)
                if (grid.order()[k] == id) return static_cast<int>(c % grid.nx());
        return -1;
    };
    EXPECT_EQ(grid.origin_x(), 0.0);
    EXPECT_EQ(cell_x(0), 0);
    xy[0] = 1.005 * cell;
    grid.build(xy, 1.0);
    EXPECT_EQ(cell_x(0), 0);
    xy[0] = 1.02 * cell;
    grid.build(xy, 1.0);
    EXPECT_EQ(cell_x(0), 1);
    // A build where no circle changes cell keeps the last order and cell starts; one where the
    // grid grows by a column although every circle keeps its cell bins afresh into the wider
    // grid (circle 1 moves left within cell 0, which widens the box; circle 2, past the last
    // column's edge, is held in its cell by the margin).
    const std::vector<std::uint32_t> order(grid.order().begin(), grid.order().end());
    const std::vector<std::uint32_t> starts(grid.cell_start().begin(), grid.cell_start().end());
    xy[0] = 1.03 * cell;
    grid.build(xy, 1.0);
    EXPECT_TRUE(std::ranges::equal(grid.order(), order));
    EXPECT_TRUE(std::ranges::equal(grid.cell_start(), starts));
    xy[4] = 4.005 * cell;
    grid.build(xy, 1.0);
    const int nx = grid.nx();
    EXPECT_EQ(cell_x(2), nx - 1);
    xy[2] = 0.001 * cell;
    grid.build(xy, 1.0);
    EXPECT_EQ(grid.nx(), nx + 1);
    ASSERT_EQ(grid.cell_start().size(), static_cast<std::size_t>(grid.nx() * grid.ny()) + 1);
    EXPECT_EQ(grid.cell_start().back(), 3u);
    EXPECT_EQ(cell_x(1), 0);
    EXPECT_EQ(cell_x(2), nx - 1); // kept in its cell, now not the last column
}

// Every particle lands in exactly one cell, in ascending id within its cell.
TEST(Grid, CellsPartitionParticles) {
    const RelaxBodies b = random_bodies(1000, 9, 30.0, 0.2, 0.2);
    UniformGrid grid;
    in_grid_order(b, grid, 0.4);
    std::vector<int> seen(1000, 0);
    const auto start = grid.cell_start();
    for (std::size_t c = 0; c + 1 < start.size(); ++c)
        for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
            ++seen[grid.order()[k]];
            if (k > start[c]) {
                EXPECT_LT(grid.order()[k - 1], grid.order()[k]);
            }
        }
    for (int s : seen) EXPECT_EQ(s, 1);
    EXPECT_GE(grid.cell(), 0.4);
}

// The counting sort splits the cells among the pool's tasks once a build has kSortSplitCircles
// circles (and 2 × kChunkGrain) or more. 60,000 circles (up to 7 tasks), binned on 1, 2, 3 and 8 threads (and on 2
// and 3 with the cells split far from even between them, ThreadPool::fix_shares), with kept
// cells, then moved and binned again four times (the later sorts split by the last sort's
// cell starts, the first by equal numbers of cells): every thread count gives the same order
// and cell starts, and the first build is the oracle's, ids stably sorted by the cell their
// centre is in.
TEST(Grid, SortIsTheSameOnAnyThreadCountAndSortsByCellThenId) {
    const std::size_t n = 60000;
    static_assert(kChunkGrain * 7 <= 60000 && kSortSplitCircles <= 60000);
    std::vector<std::vector<std::uint32_t>> orders, starts;
    // The threads' shares as they learn, and then fixed far from even, one thread with none.
    const std::vector<std::vector<double>> shares{{}, {}, {}, {}, {0.1, 0.9}, {1.0, 0.0}, {0.0, 0.3, 0.7}};
    for (std::size_t run = 0; run < shares.size(); ++run) {
        const unsigned threads =
            run < 4 ? std::vector<unsigned>{1, 2, 3, 8}[run] : static_cast<unsigned>(shares[run].size());
        ThreadPool pool(threads);
        pool.fix_shares(shares[run]);
        const RelaxBodies b = random_bodies(n, 23, 150.0, 0.2, 0.5);
        std::vector<double> xy;
        for (const Body& c : b.body) xy.push_back(c.x), xy.push_back(c.y);
        UniformGrid grid;
        grid.keep_cells(kCellHysteresis);
        Rng rng(7);
        std::vector<std::uint32_t> order, start;
        for (int round = 0; round < 5; ++round) {
            if (round > 0)
                for (double& q : xy) q += rng.uniform(-0.3, 0.3);
            grid.build(xy, 1.0, &pool);
            order.insert(order.end(), grid.order().begin(), grid.order().end());
            start.insert(start.end(), grid.cell_start().begin(), grid.cell_start().end());
            if (round > 0) continue;
            std::vector<std::uint32_t> cell(n), expected(n);
            for (std::size_t i = 0; i < n; ++i) {
                const double fx = (xy[2 * i] - grid.origin_x()) / grid.cell();
                const double fy = (xy[2 * i + 1] - grid.origin_y()) / grid.cell();
                cell[i] = static_cast<std::uint32_t>(std::clamp(fy, 0.0, grid.ny() - 1.0)) * grid.nx() +
                          static_cast<std::uint32_t>(std::clamp(fx, 0.0, grid.nx() - 1.0));
                expected[i] = static_cast<std::uint32_t>(i);
            }
            std::stable_sort(expected.begin(), expected.end(),
                             [&](std::uint32_t a, std::uint32_t c) { return cell[a] < cell[c]; });
            ASSERT_TRUE(std::ranges::equal(grid.order(), expected)) << threads << " threads";
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint32_t c = cell[grid.order()[k]];
                ASSERT_LE(grid.cell_start()[c], k);
                ASSERT_LT(k, grid.cell_start()[c + 1]);
            }
        }
        orders.push_back(std::move(order));
        starts.push_back(std::move(start));
    }
    for (std::size_t t = 1; t < orders.size(); ++t) {
        EXPECT_EQ(orders[t], orders[0]) << t;
        EXPECT_EQ(starts[t], starts[0]) << t;
    }
}

// A caller that renumbers its circles into grid order (renumber()) and places them in id order gets
// the grid order it would have got without renumbering, mapped to its new indices: the same
// cells, and within each cell the same ids in the same order. 60,000 circles (the split sort)
// on 1, 2 and 3 threads, five builds with moves between them, renumbered after the first two.
TEST(Grid, RenumberedCirclesRankedByIdSortAsTheirIds) {
    const std::size_t n = 60000;
    static_assert(kSortSplitCircles <= 60000);
    for (unsigned threads : {1u, 2u, 3u}) {
        ThreadPool pool(threads);
        const RelaxBodies b = random_bodies(n, 29, 150.0, 0.2, 0.5);
        std::vector<double> xy; // by id
        for (const Body& c : b.body) xy.push_back(c.x), xy.push_back(c.y);
        UniformGrid by_id, by_slot;
        by_id.keep_cells(kCellHysteresis);
        by_slot.keep_cells(kCellHysteresis);
        std::vector<std::uint32_t> id_of_slot(n);
        for (std::size_t k = 0; k < n; ++k) id_of_slot[k] = static_cast<std::uint32_t>(k);
        Rng rng(11);
        for (int round = 0; round < 5; ++round) {
            if (round > 0)
                for (double& q : xy) q += rng.uniform(-0.3, 0.3);
            std::vector<double> slots(2 * n);
            for (std::size_t k = 0; k < n; ++k)
                slots[2 * k] = xy[2 * id_of_slot[k]], slots[2 * k + 1] = xy[2 * id_of_slot[k] + 1];
            by_id.build(xy, 1.0, &pool);
            std::vector<std::uint32_t> slot_of_id(n);
            for (std::size_t k = 0; k < n; ++k) slot_of_id[id_of_slot[k]] = static_cast<std::uint32_t>(k);
            by_slot.build(slots, 1.0, &pool,
                          round > 0 ? std::span<const std::uint32_t>(slot_of_id) : std::span<const std::uint32_t>());
            ASSERT_TRUE(std::ranges::equal(by_slot.cell_start(), by_id.cell_start()))
                << threads << " threads, " << round;
            for (std::size_t k = 0; k < n; ++k)
                ASSERT_EQ(id_of_slot[by_slot.order()[k]], by_id.order()[k])
                    << threads << " threads, " << round << ", " << k;
            if (round < 2) { // the caller takes the grid's order, and tells the grid so
                std::vector<std::uint32_t> moved(n);
                for (std::size_t k = 0; k < n; ++k) moved[k] = id_of_slot[by_slot.order()[k]];
                id_of_slot = std::move(moved);
                by_slot.renumber();
                for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(by_slot.order()[k], k);
            }
        }
    }
}

// Jacobi on the grid equals Jacobi over all pairs up to the order in which each circle's
// corrections are summed (grid cells vs index order): agreement to rounding.
// Gauss–Seidel visits pairs in another order than all-pairs (even rows, then odd rows), so its
// result differs by design; both must remove most of the overlap.
TEST(Grid, RelaxationAgreesWithAllPairsOracle) {
    const RelaxBodies b = random_bodies(400, 5, 15.0, 0.2, 0.5);
    UniformGrid grid;
    ThreadPool pool(1);
    RelaxBodies grid_j = in_grid_order(b, grid, 1.0);
    RelaxBodies all_j = b;
    relax_pass(RelaxMode::jacobi, grid, grid_j, pool);
    relax_pass_all_pairs(RelaxMode::jacobi, all_j);
    for (std::size_t k = 0; k < grid_j.size(); ++k) {
        const Body& g = grid_j.body[k];
        const Body& a = all_j.body[grid_j.id[k]];
        EXPECT_NEAR(g.x, a.x, 1e-13); // sums of ≤ 10 terms of size ≤ 1 in another order
        EXPECT_NEAR(g.y, a.y, 1e-13);
    }
    auto total_overlap = [](RelaxBodies r) {
        double sum = 0.0;
        for (std::size_t i = 0; i < r.size(); ++i)
            for (std::size_t j = i + 1; j < r.size(); ++j)
                sum += std::max(0.0, r.body[i].r + r.body[j].r - distance(r.body[i], r.body[j]));
        return sum;
    };
    RelaxBodies grid_gs = in_grid_order(b, grid, 1.0);
    RelaxBodies all_gs = b;
    for (int pass = 0; pass < 20; ++pass) {
        relax_pass(RelaxMode::gauss_seidel, grid, grid_gs, pool);
        relax_pass_all_pairs(RelaxMode::gauss_seidel, all_gs);
    }
    const double before = total_overlap(b);
    EXPECT_LT(total_overlap(grid_gs), 0.05 * before);
    EXPECT_LT(total_overlap(all_gs), 0.05 * before);
}

// The Gauss–Seidel pass's pair arithmetic (gauss_seidel_pair, whose factors are products
// worked out beside the chain where 1/(w₁ + w₂) is exact) gives the bits of the correction as
// docs/physics.md writes it, f = (1 − reach/‖d‖)/(w₁ + w₂), c₁ += w₁ f d, c₂ −= w₂ f d, with
// reach/‖d‖ = √d² · (reach/d²) and, where 1/(w₁ + w₂) is exact, f = (1 − reach/‖d‖) · 1/(w₁ + w₂):
// 20,000 random pairs, overlapping or not, with weights of powers of two, other weights and
// static circles.
TEST(Relax, PairArithmeticGivesTheCorrectionsBits) {
    Rng rng(29);
    const double weights[] = {1.0, 1.0, 1.0, 0.5, 2.0, 0.25, 0.0, 1.0 / 3.0, 0.7};
    std::size_t moved = 0;
    for (int k = 0; k < 20000; ++k) {
        const double r1 = rng.uniform(0.2, 0.6), r2 = rng.uniform(0.2, 0.6), gap = rng.uniform(0.0, 1.05);
        const double angle = rng.uniform(0.0, 6.283185307179586), x = rng.uniform(1.0, 3.0), y = rng.uniform(1.0, 3.0);
        const double d = gap * (r1 + r2);
        RelaxBodies pair;
        pair.body.push_back({x, y, r1, weights[rng.next_u64() % 9]});
        pair.body.push_back({x + d * std::cos(angle), y + d * std::sin(angle), r2, weights[rng.next_u64() % 9]});
        pair.id = {0, 1};
        UniformGrid grid;
        RelaxBodies walk = in_grid_order(pair, grid, 1.2);
        RelaxBodies expected = walk;
        Body &p = expected.body[0], &q = expected.body[1];
        const double dx = q.x - p.x, dy = q.y - p.y, d2 = dx * dx + dy * dy, reach = p.r + q.r, wsum = p.w + q.w;
        if (d2 < reach * reach && wsum > 0.0) {
            const double share = 1.0 - std::sqrt(d2) * (reach / d2);
            double inv, f;
            f = exact_reciprocal(wsum, inv) ? share * inv : share / wsum;
            const double mp = p.w * f, mq = -q.w * f;
            p.x += mp * dx, p.y += mp * dy, q.x += mq * dx, q.y += mq * dy;
        }
        ThreadPool pool(1);
        relax_pass(RelaxMode::gauss_seidel, grid, walk, pool);
        for (std::size_t c = 0; c < 2; ++c) {
            ASSERT_EQ(walk.body[c].x, expected.body[c].x) << "pair " << k;
            ASSERT_EQ(walk.body[c].y, expected.body[c].y) << "pair " << k;
        }
        moved += walk.body[0].x != pair.body[walk.id[0]].x;
    }
    EXPECT_GT(moved, 10000u); // a real test: most pairs overlapped and moved
}

// The same pass on 1, 2 and 3 threads gives bit-identical circles.
TEST(Relax, ThreadCountDoesNotChangeResults) {
    const RelaxBodies b = random_bodies(5000, 11, 40.0, 0.25, 0.5);
    UniformGrid grid;
    const RelaxBodies sorted = in_grid_order(b, grid, 1.0);
    for (RelaxMode mode : {RelaxMode::jacobi, RelaxMode::gauss_seidel}) {
        std::vector<RelaxBodies> out;
        for (unsigned t : {1u, 2u, 3u}) {
            ThreadPool pool(t);
            RelaxBodies r = sorted;
            for (int pass = 0; pass < 3; ++pass) relax_pass(mode, grid, r, pool);
            out.push_back(r);
        }
        for (std::size_t k = 0; k < sorted.size(); ++k) {
            ASSERT_EQ(out[0].body[k].x, out[1].body[k].x);
            ASSERT_EQ(out[0].body[k].y, out[2].body[k].y);
        }
    }
}

// A Gauss–Seidel pass with the walls clamps as it goes (each odd row's task clamps its rows
// once no pair moves them again). The independent check: clamp_to_window on the pass's result
// changes no circle and sets the same wall flags. Circles start up to 5 % of the box outside it, a seventeenth
// of them static; a pile of many rows and a single row (no odd row at all), 1 and 3 threads.
TEST(Relax, GaussSeidelClampsEveryCircleAsItGoes) {
    RelaxBodies row;
    for (std::uint32_t i = 0; i < 40; ++i)
        row.body.push_back({0.45 * i - 0.3, 0.4, 0.25, 1.0}), row.id.push_back(i); // overlapping, past x = 0
    for (const RelaxBodies& shape : {random_bodies(5000, 17, 40.0, 0.25, 0.5), row}) {
        UniformGrid grid;
        RelaxBodies sorted = in_grid_order(shape, grid, 1.0);
        sorted.walls = true, sorted.width = 40.0, sorted.height = shape.size() > 40 ? 40.0 : 2.0;
        for (unsigned threads : {1u, 3u}) {
            ThreadPool pool(threads);
            RelaxBodies b = sorted;
            relax_pass(RelaxMode::gauss_seidel, grid, b, pool);
            RelaxBodies clamped = b;
            clamp_to_window(clamped, b.width, b.height, pool);
            std::size_t moved = 0;
            for (std::size_t k = 0; k < b.size(); ++k) {
                EXPECT_EQ(clamped.body[k].x, b.body[k].x) << k;
                EXPECT_EQ(clamped.body[k].y, b.body[k].y) << k;
                EXPECT_EQ(clamped.touching_wall[k], b.touching_wall[k]) << k;
                moved += b.body[k].x != sorted.body[k].x || b.body[k].y != sorted.body[k].y;
            }
            EXPECT_GT(moved, b.size() / 4); // a real test: the pass and the clamp moved circles
        }
    }
}

// The velocity pass over the pairs the last Gauss–Seidel pass listed (kContactListMargin) gives
// the grid walk's result bit for bit, when no pair closes by more than the margin after the
// pass visits it: here a jittered hexagonal pile, its circles overlapping by up to 2 % of the
// radii, moving at up to 1 m/s, some outside the floor, on 1 and 3 threads, with and without
// restitution and friction.
// A hexagonal pile of 38 × 30 circles of radius about r = 0.5 in a 40 × 30 window with walls,
// each centre jittered by up to `jitter`, radii within 1 %, weights 1/m for m in [0.5, 2]; the
// bottom row's jitter takes some below the floor.
RelaxBodies jittered_pile(Rng& rng, double jitter) {
    RelaxBodies pile;
    pile.walls = true;
    pile.width = 40.0;
    pile.height = 30.0;
    const double r = 0.5, row = r * std::sqrt(3.0);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 38; ++x) {
            const double cx = 0.5 + r * (y % 2) + 2.0 * r * x, cy = 0.45 + row * y;
            pile.body.push_back({cx + rng.uniform(-jitter, jitter), cy + rng.uniform(-jitter, jitter),
                                 r * rng.uniform(0.99, 1.01), 1.0 / rng.uniform(0.5, 2.0)});
            pile.id.push_back(static_cast<std::uint32_t>(pile.id.size()));
        }
    return pile;
}

TEST(Contact, ListedPairsGiveTheGridWalksResult) {
    Rng rng(21);
    const RelaxBodies pile = jittered_pile(rng, 0.01);
    const double r = 0.5;
    const std::size_t n = pile.size();
    UniformGrid grid;
    const RelaxBodies sorted = in_grid_order(pile, grid, 2.0 * 1.01 * r);
    std::vector<Motion> moving(n);
    for (Motion& v : moving) {
        v.ax = rng.uniform(-1.0, 1.0), v.ay = rng.uniform(-1.0, 1.0);
        v.vx = v.ax, v.vy = v.ay;
    }
    std::vector<double> start(2 * n);
    for (std::size_t k = 0; k < n; ++k) start[2 * k] = sorted.body[k].x, start[2 * k + 1] = sorted.body[k].y;
    std::vector<Material> material(n);
    for (Material& m : material) m = {rng.uniform() < 0.5 ? 0.6 : 0.0, rng.uniform() < 0.5 ? 0.3 : 0.0};
    for (bool with_material : {false, true}) {
        struct Result {
            RelaxBodies b;
            std::vector<Motion> m;
        };
        auto run = [&](bool listed, unsigned threads) {
            ThreadPool pool(threads);
            Result out{sorted, moving};
            ContactLists lists;
            std::vector<std::uint8_t> at_wall(n, 0);
            ContactParams p;
            p.threshold = 0.1; // a third of these contacts bounce
            p.h = 1.0 / 480.0;
            if (with_material) p.material = &material, p.start = start.data(), p.at_wall = at_wall.data();
            relax_pass(RelaxMode::gauss_seidel, grid, out.b, pool, listed ? &lists : nullptr);
            clamp_to_window(out.b, pile.width, pile.height, pool);
            for (std::size_t k = 0; k < n; ++k) // the push's speed, as the Solver adds it
                out.m[k].vx += (out.b.body[k].x - start[2 * k]) / p.h,
                    out.m[k].vy += (out.b.body[k].y - start[2 * k + 1]) / p.h;
            VelocityScratch scratch;
            velocity_pass(grid, listed ? &lists : nullptr, out.b, out.m, p, scratch, pool);
            if (listed) {
                std::size_t listed_pairs = 0;
                for (const auto& list : lists.parity[0]) listed_pairs += list.size();
                for (const auto& list : lists.parity[1]) listed_pairs += list.size();
                EXPECT_GT(listed_pairs, 2u * n); // a real test: the pile's contacts are listed (3 a circle inside)
            }
            return out;
        };
        const Result walk = run(false, 1);
        for (unsigned threads : {1u, 3u}) {
            const Result list = run(true, threads);
            for (std::size_t k = 0; k < n; ++k) {
                ASSERT_EQ(list.b.body[k].x, walk.b.body[k].x) << k;
                ASSERT_EQ(list.b.body[k].y, walk.b.body[k].y) << k;
                ASSERT_EQ(list.m[k].vx, walk.m[k].vx) << "material " << with_material << ", body " << k;
                ASSERT_EQ(list.m[k].vy, walk.m[k].vy) << "material " << with_material << ", body " << k;
            }
        }
    }
}

// A step's later Gauss–Seidel passes run over the pairs its first pass listed
// (relax_pass_listed), and give the grid walk's result bit for bit, circles and wall flags,
// when no pair closes by more than kContactListMargin of its radii after the first pass visits
// it: here the jittered pile with centres up to 4 % of a radius off, its circles overlapping by
// up to 8 % of the radii, three passes as a step runs them, on 1 and 3 threads.
TEST(Relax, LaterPassesOverTheListGiveTheGridWalksResult) {
    Rng rng(23);
    const RelaxBodies pile = jittered_pile(rng, 0.02);
    UniformGrid grid;
    RelaxBodies sorted = in_grid_order(pile, grid, 2.0 * 1.01 * 0.5);
    sorted.walls = true, sorted.width = pile.width, sorted.height = pile.height;
    auto run = [&](bool listed, unsigned threads, int passes) {
        ThreadPool pool(threads);
        RelaxBodies b = sorted;
        ContactLists lists;
        for (int pass = 0; pass < passes; ++pass) {
            if (listed && pass > 0)
                relax_pass_listed(b, lists, pool);
            else
                relax_pass(RelaxMode::gauss_seidel, grid, b, pool, listed ? &lists : nullptr);
        }
        return b;
    };
    const RelaxBodies walk = run(false, 1, 3), first = run(false, 1, 1);
    std::size_t moved_later = 0, at_wall = 0;
    for (std::size_t k = 0; k < walk.size(); ++k) {
        moved_later += walk.body[k].x != first.body[k].x || walk.body[k].y != first.body[k].y;
        at_wall += walk.touching_wall[k];
    }
    EXPECT_GT(moved_later, walk.size() / 4); // a real test: the later passes move circles
    EXPECT_GT(at_wall, 38u);                 // and the floor holds its row
    for (unsigned threads : {1u, 3u}) {
        const RelaxBodies list = run(true, threads, 3);
        for (std::size_t k = 0; k < walk.size(); ++k) {
            ASSERT_EQ(list.body[k].x, walk.body[k].x) << threads << " threads, body " << k;
            ASSERT_EQ(list.body[k].y, walk.body[k].y) << threads << " threads, body " << k;
            ASSERT_EQ(list.touching_wall[k], walk.touching_wall[k]) << threads << " threads, body " << k;
        }
    }
}

// More velocity sweeps (ContactParams::sweeps) never add energy and converge on the answer.
// A column of 8 equal circles standing touching on the floor, at rest before the passes
// (ṽ = 0), that a position pass has pushed up, the k-th at (k + 1) × 0.1 m/s: every contact
// keeps at most ṽₙ = 0, so the answer is the whole column at rest. Each sweep's contact is a
// projection, in the mass metric, onto a convex set holding v = 0 (vₙ ≤ ṽₙ with ṽₙ ≥ 0), so
// the kinetic energy can only fall from sweep to sweep (bound: 1e-15 J of rounding). One sweep
// leaves most of the push in the column (measured 94 %), the hop of docs/physics.md
// "Contacts"; a sweep hands it on by about one contact, so 64 leave 0.7 % and 1024 less than
// 1e-9 of it (measured 3e-35). The result is the same for 1 and 3 threads, bit for bit.
TEST(Contact, VelocitySweepsNeverAddEnergyAndBringAPushedColumnToRest) {
    RelaxBodies column;
    column.walls = true;
    column.width = 10.0;
    column.height = 20.0;
    for (int k = 0; k < 8; ++k) {
        column.body.push_back({5.0, 0.5 + k, 0.5, 1.0});
        column.id.push_back(static_cast<std::uint32_t>(k));
    }
    UniformGrid grid;
    const RelaxBodies sorted = in_grid_order(column, grid, 1.0);
    auto energy = [](const std::vector<Motion>& m) {
        double e = 0.0;
        for (const Motion& v : m) e += 0.5 * (v.vx * v.vx + v.vy * v.vy);
        return e;
    };
    auto solve = [&](int sweeps, unsigned threads) {
        ThreadPool pool(threads);
        RelaxBodies b = sorted; // in_grid_order keeps the circles, not the walls
        b.walls = true, b.width = column.width, b.height = column.height;
        clamp_to_window(b, b.width, b.height, pool); // flags the circle on the floor
        std::vector<Motion> m(b.size());
        for (std::size_t k = 0; k < b.size(); ++k) m[k] = {0.0, 0.1 * (b.id[k] + 1), 0.0, 0.0};
        ContactParams p;
        p.h = 1.0 / 480.0;
        p.sweeps = sweeps;
        VelocityScratch scratch;
        velocity_pass(grid, nullptr, b, m, p, scratch, pool);
        return m;
    };
    double before = 0.0;
    for (int k = 0; k < 8; ++k) before += 0.5 * 0.01 * (k + 1) * (k + 1);
    double last = before;
    for (const int sweeps : {1, 2, 4, 8, 16, 32, 64, 256, 1024}) {
        const std::vector<Motion> m = solve(sweeps, 1);
        const double e = energy(m);
        EXPECT_LE(e, last + 1e-15) << sweeps << " sweeps";
        if (sweeps == 1) {
            EXPECT_GT(e, 0.1 * before); // one sweep leaves the column moving
        }
        if (sweeps == 1024) {
            EXPECT_LT(e, 1e-9 * before);
        }
        const std::vector<Motion> m3 = solve(sweeps, 3);
        for (std::size_t k = 0; k < m.size(); ++k) ASSERT_EQ(m[k].vy, m3[k].vy) << sweeps << " sweeps, body " << k;
        std::printf("%d sweeps: %.3g of the column's kinetic energy left\n", sweeps, e / before);
        last = e;
    }
}

} // namespace
} // namespace vbx
