#pragma once
// The instruction sets the contact passes run on (docs/performance.md "Instruction sets"). The
// hot loops are compiled twice, for baseline x86-64 and for x86-64-v3 (AVX2, as on CPUs since
// 2013 and 2015), and the best one this CPU runs is picked at start-up: one binary runs on any
// x86-64. Both give the same results bit for bit (no fused multiply-add is formed, and no
// sum is reordered), so the choice changes only the speed.
#include <cstdint>

#include <verletbox/names.h>

namespace vbx {

enum class Kernels : std::uint8_t {
    baseline,  // x86-64 as every 64-bit x86 CPU has it (SSE2); the only one off x86-64 or with clang
    x86_64_v3, // AVX2, BMI2, FMA available (FMA is not used: results stay those of baseline)
};

template <>
struct EnumNames<Kernels> {
    static constexpr EnumName<Kernels> rows[] = {{Kernels::baseline, "baseline"}, {Kernels::x86_64_v3, "x86-64-v3"}};
};

/// The best kernels this CPU and build run.
Kernels best_kernels();
/// The kernels the passes use now: best_kernels() unless use_kernels() chose others.
Kernels active_kernels();
/// Use `k` from now on, in every world of the process (for measuring one against the other).
/// Throws std::invalid_argument when this CPU or build cannot run them.
void use_kernels(Kernels k);

} // namespace vbx
