#pragma once
// What a scene's [collisions] block declares: plain data shared by the scene and the solver.

namespace vbx {

enum class RelaxMode {
    jacobi,       // the slides: sum every circle's corrections, then move them all
    gauss_seidel, // move each pair at once, in a fixed order
};

enum class MassSplit {
    equal, // each of a pair moves half of the overlap (the slides)
    mass,  // each moves in proportion to the other's mass (by inverse mass)
};

enum class BroadPhase {
    grid,      // uniform grid, cell = largest diameter: O(N)
    all_pairs, // every pair: O(N²), the oracle
};

struct CollisionDef {
    int passes = 1; // relaxation passes per step
    RelaxMode mode = RelaxMode::gauss_seidel;
    MassSplit split = MassSplit::equal;
    BroadPhase broad_phase = BroadPhase::grid;
    bool circles = true; // relax overlapping circle pairs
    bool window = true;  // keep circles inside the window
};

} // namespace vbx
