#pragma once
// The tuning constants of the core, each with its reason, in one place (as Box2D's constants.h).
// The contact constants change results (and the pinned state hashes); the others change only
// speed or what is refused.

#include <cstddef>
#include <cstdint>
#include <limits>

namespace vbx {

/// Two circles are in contact when ‖d‖ < (r₁ + r₂)(1 + kContactTolerance). The velocity pass
/// acts on these pairs, and `contacts` in the overlap statistics counts them. A Gauss–Seidel
/// sweep leaves a pair it corrected a hair apart when a later pair pushes one of them on;
/// 1e-3 of the radii keeps such pairs in contact (below a pixel in any frame), while a pair
/// that is really apart is not stopped early by more than that.
inline constexpr double kContactTolerance = 1e-3;

/// A step's first Gauss–Seidel position pass lists each pair it visits closer than
/// (r₁ + r₂)(1 + kContactTolerance + kContactListMargin); the step's later passes and its
/// velocity pass test only these, at the positions they meet, instead of walking the grid
/// again. A pair is missed only if it closes by more than the margin after the first pass
/// visited it, and it is then met in the next step. That takes pushes of a tenth of the radii:
/// pile_5k has none in 10 s; pile_100k misses 16 pairs in its 4,800 steps, in the steps where
/// its landing pile holds overlaps of up to 0.22 m (44 % of a radius). With this margin the
/// velocity pass's result is the grid walk's, bit for bit, on every shipped scene but pile_100k
/// and hard_huge_circle (circles that cannot fit in their window), and a pile's lists hold few
/// pairs besides its contacts. Against the walk, medians of 8 alternating runs of 200 frames:
/// pile_20k 0.91x the time at 1 and at 2 threads; pile_100k (60 frames, 2 threads, 4 runs) 0.81x.
inline constexpr double kContactListMargin = 0.1;

/// The impulse pass (impulse.h) sweeps its contacts once a step, warm-started from the last
/// step's impulses. Its first two passes have no such start (the first has no impulses yet;
/// the second meets a whole step of the forces after the first step's half kick of the
/// second-order start), and are swept until no contact's λ changes by more than
/// kImpulseSettled (m/s; over a 10 s run that is a drift under 1e-11 m), at most
/// kMaxInitialImpulseSweeps times. A pile placed touching at rest (rest_pyramid.toml,
/// rest_hex.toml) then never moves: each sweep passes a push on by about one row, and their
/// eight rows settle within a few hundred sweeps. With one sweep there as well, rest_hex sank
/// 7.6 µm and rest_pyramid 0.33 mm while the impulses built up.
inline constexpr double kImpulseSettled = 1e-14;
inline constexpr int kMaxInitialImpulseSweeps = 10000;

/// Passes spent at t = 0 pushing circles that were placed overlapping apart without giving them
/// speed (positions and previous positions move together). A scene that still overlaps after
/// these is denser than its window allows (`check` says so); its run goes on from there.
inline constexpr int kMaxInitialSeparationPasses = 20000;
/// Densest packing of equal circles in the plane (hexagonal, Thue's theorem): π/(2√3) of the area.
inline constexpr double kHexagonalPacking = 0.9068996821171089;
/// The passes' cap for moving circles that cannot fit in their window at all: more circle area
/// than window, or, all of one radius, more than the densest packing of equal circles,
/// π/(2√3) ≈ 90.7 % of it (Thue's theorem). No number of passes separates those; they only move
/// the jam about. 20,000 circles of r = 0.5 m in a 60 × 60 m window (436 % of it) moved some
/// circle by more than 2.5 m in every pass sampled of the 20,000, 155 s before the first step
/// (4.6 s with this cap); a feasible jam, 100,000 circles placed 10 % into each other with room
/// around them, was still spreading out after 20,000 plain passes (it settles in 7,999 with the
/// over-relaxed tail, kSeparationPlainPasses), so the passes alone cannot tell the two apart,
/// and the area can.
/// hard_huge_circle.toml (a circle wider than its window, which the clamp holds at the middle)
/// settles in 192 passes under this cap. The test is sufficient, not necessary: 110 circles of
/// r = 0.5 m in a 10 × 10 m window cover 86.4 % of it, yet more than its hexagonal rows hold
/// (105), and are given kMaxInitialSeparationPasses; placed at random (seed 3, as in the CLI
/// tests) they stop moving after 2,451 passes with overlap left, which `run` warns about.
inline constexpr int kMaxJammedSeparationPasses = 1024;
/// The initial separation's plain passes, before it over-relaxes: a jam still spreading after
/// these gets each push kSeparationOverRelaxation times its overlap. Gauss–Seidel spreads a
/// jam's overlap as diffusion does, in passes that grow with the square of its width; pushing
/// past the overlap (successive over-relaxation, ω near 2 as Young's ω = 2/(1 + sin(π/n)) for
/// an n × n grid) spreads it in passes that grow with the width. Lattices of r = 0.5 m placed
/// 10 % into themselves, with room around them: 40 × 40 settled in 7,128 plain passes and
/// 4,198 with the over-relaxed tail; 64 × 64 and 150 × 150 were still spreading at the cap of
/// 20,000 plain passes and settle in 4,828 and 4,781; 316 × 316 (about 100,000 circles) in
/// 7,999 (49 s on 2 threads, where 20,000 plain passes took 2–3 minutes and left overlap).
/// Plain passes come first because an over-relaxed push leaves a pair apart by up to (ω − 1)
/// times its overlap where a plain one leaves it touching; by 4,096 passes the overlap left is
/// what the slow spread holds, not what was placed. 4,096 is above every shipped scene's count
/// (hard_same_point's 500 circles at one point take 2,656), so no shipped scene changes.
inline constexpr int kSeparationPlainPasses = 4096;
/// ω of the over-relaxed passes (see kSeparationPlainPasses): 1.9 and 1.95 settled the lattices
/// above alike (6,132 and 4,458 passes for 80 × 80; 1.5 took 19,221, 1.8 9,028). Jacobi passes
/// too (mode = "jacobi", each circle moved ω times its summed corrections): 50 × 50 settled in
/// 4,195 passes against 10,460 plain, 100 × 100 in 6,534 where 20,000 plain left it spreading
/// (ω = 1.6: 15,958).
inline constexpr double kSeparationOverRelaxation = 1.9;
/// The initial separation stops once no circle moves by more than this times the window's
/// larger side in a pass: 64 ulps of a coordinate there, rounding and nothing more.
inline constexpr double kInitialSeparationSettled = 64.0 * std::numeric_limits<double>::epsilon();

/// Work a parallel stage gives each task, in particles: below 8192 a chunk is done in about
/// the time a wake-up through the pool costs (measured on pile_5k: fewer, larger chunks were
/// faster below this). Chunking never changes results (every index is handled by one task).
inline constexpr std::size_t kChunkGrain = 8192;

/// How a stage's parts follow the threads' speeds (ThreadPool::run_parts): each run moves a
/// thread's share this fraction of the way to its speed's fraction, so that one slow run (the
/// thread descheduled) moves it by a quarter and a lasting difference is followed within
/// about ten runs (a stage runs several times a step). No thread's share falls below this
/// fraction of an even one, so every thread is still timed, and parts of fewer units than
/// kSplitMinUnits are not timed at all (a clock read costs about what 256 circles do).
inline constexpr double kSplitLearningRate = 0.25;
inline constexpr double kSplitMinShare = 0.25;
inline constexpr std::size_t kSplitMinUnits = 256;

/// The grid's counting sort is split among the pool's tasks from this many circles on (each
/// task reads every circle's cell and sorts its own range of cells). Measured by stage on 2
/// threads, whole runs: pile_100k's sorts took 905 ms split against 1224 ms on one task, but
/// pile_20k's 365 against 290.
inline constexpr std::size_t kSortSplitCircles = 50000;

/// Every this many grid sorts the solver's arrays take the grid's order (Solver::renumber), so
/// that copying the circles into grid order and back reads and writes memory almost in order.
/// A renumbering costs about what two steps' copies do, and the order decays slowly (a few
/// circles change cell at a sort): in a first trial pile_100k ran as fast renumbering every 50
/// sorts as every 400; at 64, 0.965x the time of never on 1 thread (docs/performance.md).
inline constexpr std::uint64_t kRenumberSorts = 64;

/// Renumbering is on from this many circles (Solver::renumber): below, the state fits in the
/// L2 cache, and the renumberings and the kept positions by id cost more than in-order copies
/// save (pile_20k, 2 threads: 1.148x against 1.111x the time of the positions-only baseline
/// with it, 6 alternating runs).
inline constexpr std::size_t kRenumberCircles = 50000;

/// A coordinate past this magnitude stops the run as "runaway" (RunError, exit 3), like a NaN:
/// squared in the kinetic energy and the contact tests it would overflow to infinity long
/// before it became a NaN, and no scene's window is within 100 orders of magnitude of it.
inline constexpr double kRunawayCoordinate = 1e150;

/// The uniform grid has at most max(kMinGridCells, kGridCellsPerCircle · N) cells: cells are
/// the largest diameter wide, but a few large circles in a huge window would otherwise ask for
/// billions of empty cells. Four a circle keeps the cell arrays a few times the body arrays.
inline constexpr double kMinGridCells = 4096.0;
inline constexpr double kGridCellsPerCircle = 4.0;

/// The solver's grid keeps a circle in its cell while its centre is within this fraction of a
/// cell outside it (UniformGrid::keep_cells; cells 1/(1 − 2·0.01) = 1.02 diameters wide). A
/// circle on a cell boundary otherwise changes cells with every rounding-sized move, and the
/// Gauss–Seidel order of its pairs, and the pass's result, with it: rest_hex's rows, whose
/// centres sit on boundaries, jittered at 3.5e-7 J a circle for ever; now they rest (2.4e-26 J).
/// In pile_5k a column pushed out of a 4.9 mm overlap as its circle crossed x = 1.5 m hopped
/// off at 0.43 m/s; its median settled energy over seeds 1–24 went from 5.5e-6 to 2.9e-6 J a
/// circle, over seeds 25–48 it stayed (6.6e-6, 6.4e-6). The larger cells cost pile_20k 1.04–1.07x
/// the time (docs/physics.md "Contacts").
inline constexpr double kCellHysteresis = 0.01;

/// The O(N²) all-pairs broad phase (the oracle of the grid tests) is refused above this many
/// circles: 50,000 circles are 1.25e9 pair tests a pass, seconds a step.
inline constexpr std::size_t kAllPairsLimit = 50'000;

} // namespace vbx
