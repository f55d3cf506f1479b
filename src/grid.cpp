#include "grid.h"

#include <algorithm>
#include <cmath>

namespace vbx {

void UniformGrid::build(std::span<const double> xy, double width, double height, double min_cell, ThreadPool* pool) {
    const std::size_t n = xy.size() / 2;
    const double max_cells = std::max<double>(4096.0, 4.0 * static_cast<double>(n));
    cell_ = std::max({min_cell, std::sqrt(width * height / max_cells), 1e-9});
    nx_ = std::max(1, static_cast<int>(std::ceil(width / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height / cell_)));
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    const double inv = 1.0 / cell_;

    // Counting sort by cell, stable in particle id: count, prefix-sum, place.
    cell_of_.resize(n);
    start_.assign(cells + 1, 0);
    const double max_x = static_cast<double>(nx_ - 1), max_y = static_cast<double>(ny_ - 1);
    auto bin = [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            // Clamp before converting: a far-away centre must not index outside the grid. Written
            // as comparisons (minsd/maxsd), which also send NaN to cell 0.
            double fx = xy[2 * i] * inv, fy = xy[2 * i + 1] * inv;
            fx = fx > 0.0 ? fx : 0.0;
            fy = fy > 0.0 ? fy : 0.0;
            fx = fx < max_x ? fx : max_x;
            fy = fy < max_y ? fy : max_y;
            cell_of_[i] = static_cast<std::uint32_t>(static_cast<int>(fy) * nx_ + static_cast<int>(fx));
        }
    };
    const std::size_t tasks = pool ? std::min<std::size_t>(pool->threads(), std::max<std::size_t>(1, n / 8192)) : 1;
    if (tasks > 1)
        pool->run(tasks, [&](std::size_t t) { bin(t * n / tasks, (t + 1) * n / tasks); });
    else
        bin(0, n);
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.resize(n);
    std::vector<std::uint32_t>& fill = cell_of_; // reuse: after placing, cell_of_ is not needed
    std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor[fill[i]]++] = static_cast<std::uint32_t>(i);
}

} // namespace vbx
