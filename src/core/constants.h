#pragma once
// The tuning constants of the core, each with its reason, in one place (as Box2D's constants.h).
// The contact constants change results (and the pinned state hashes); the others change only
// speed or what is refused.

#include <cstddef>

namespace vbx {

/// Two circles are in contact when ‖d‖ < (r₁ + r₂)(1 + kContactTolerance). The velocity pass
/// acts on these pairs, and `contacts` in the overlap statistics counts them. A Gauss–Seidel
/// sweep leaves a pair it corrected a hair apart when a later pair pushes one of them on;
/// 1e-3 of the radii keeps such pairs in contact (below a pixel in any frame), while a pair
/// that is really apart is not stopped early by more than that.
inline constexpr double kContactTolerance = 1e-3;

/// Passes spent at t = 0 pushing circles that were placed overlapping apart without giving them
/// speed (positions and previous positions move together). A scene that still overlaps after
/// these is denser than its window allows (`check` says so); its run goes on from there.
inline constexpr int kMaxInitialSeparationPasses = 20000;

/// Work a parallel stage gives each task, in particles: below 8192 a chunk is done in about
/// the time a wake-up through the pool costs (measured on pile_5k: fewer, larger chunks were
/// faster below this). Chunking never changes results (every index is handled by one task).
inline constexpr std::size_t kChunkGrain = 8192;

/// A coordinate past this magnitude stops the run as "runaway" (RunError, exit 3), like a NaN:
/// squared in the kinetic energy and the contact tests it would overflow to infinity long
/// before it became a NaN, and no scene's window is within 100 orders of magnitude of it.
inline constexpr double kRunawayCoordinate = 1e150;

/// The uniform grid has at most max(kMinGridCells, kGridCellsPerCircle · N) cells: cells are
/// the largest diameter wide, but a few large circles in a huge window would otherwise ask for
/// billions of empty cells. Four a circle keeps the cell arrays a few times the body arrays.
inline constexpr double kMinGridCells = 4096.0;
inline constexpr double kGridCellsPerCircle = 4.0;

/// The O(N²) all-pairs broad phase (the oracle of the grid tests) is refused above this many
/// circles: 50,000 circles are 1.25e9 pair tests a pass, seconds a step.
inline constexpr std::size_t kAllPairsLimit = 50'000;

} // namespace vbx
