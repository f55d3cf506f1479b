#include "kernels.h"

#include <stdexcept>
#include <string>

namespace vbx {

Kernels best_kernels() {
#if VBX_KERNELS_V3
    static const Kernels best = [] {
        __builtin_cpu_init(); // may run before the constructors that would otherwise do it
        return __builtin_cpu_supports("x86-64-v3") ? Kernels::x86_64_v3 : Kernels::baseline;
    }();
    return best;
#else
    return Kernels::baseline;
#endif
}

namespace detail {
std::atomic<Kernels> active_kernels_{best_kernels()};
} // namespace detail

Kernels active_kernels() { return detail::active_kernels_.load(std::memory_order_relaxed); }

void use_kernels(Kernels k) {
    if (k == Kernels::x86_64_v3 && best_kernels() != Kernels::x86_64_v3)
        throw std::invalid_argument(std::string("kernels ") + std::string(name_of(k)) +
                                    ": this CPU or build runs only " + std::string(name_of(best_kernels())));
    detail::active_kernels_.store(k, std::memory_order_relaxed);
}

} // namespace vbx
