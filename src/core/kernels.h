#pragma once
// Runtime dispatch of the hot loops (verletbox/kernels.h): with_kernels(fn) runs fn compiled for
// the active instruction set. fn (a lambda) and everything it calls that can be inlined is
// compiled into each of two clones, one for baseline x86-64 and one for x86-64-v3 (`flatten`
// inlines the whole call tree into the clone, so the loops themselves get the wider ISA).
// The choice is one relaxed load per call: call it once per task, around a loop, not per item.
#include <atomic>

#include <verletbox/kernels.h>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VBX_KERNELS_V3 1 // GCC: `target("arch=…")` and `flatten` on a template, as used below
#else
#define VBX_KERNELS_V3 0
#endif

namespace vbx {

namespace detail {
extern std::atomic<Kernels> active_kernels_;

template <class Fn>
[[gnu::flatten]] inline void on_baseline(Fn& fn) {
    fn();
}
#if VBX_KERNELS_V3
template <class Fn>
[[gnu::flatten, gnu::target("arch=x86-64-v3")]] inline void on_x86_64_v3(Fn& fn) {
    fn();
}
#endif
} // namespace detail

template <class Fn>
inline void with_kernels(Fn&& fn) {
#if VBX_KERNELS_V3
    if (detail::active_kernels_.load(std::memory_order_relaxed) == Kernels::x86_64_v3) {
        detail::on_x86_64_v3(fn);
        return;
    }
#endif
    detail::on_baseline(fn);
}

} // namespace vbx
