#pragma once
// Tuning constants of the contact solver, each with its reason. Changing one changes results
// (and the pinned state hashes); the tests that pin them say which.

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

} // namespace vbx
