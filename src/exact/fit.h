#pragma once
// Least-squares fits used to read convergence orders off error sweeps.
#include <cmath>
#include <cstddef>
#include <span>

namespace vbx {

/// Least-squares slope of log(error) against log(h): the observed order p in error ≈ C hᵖ.
inline double fitted_order(std::span<const double> hs, std::span<const double> errors) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(hs.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
        const double x = std::log(hs[i]), y = std::log(errors[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace vbx
