#pragma once
// Uniform-grid broad phase: centres binned into square cells no smaller than the largest
// diameter, so two overlapping circles always sit in the same or adjacent cells.
#include <cstdint>
#include <span>
#include <vector>

#include "thread_pool.h"

namespace vbx {

class UniformGrid {
public:
    /// Bin 2D centres (x0 y0 x1 y1 …) over the window [0, width] × [0, height] with cells of at
    /// least `min_cell`; centres outside the window go to the border cells (still adjacent-safe:
    /// clamping a cell coordinate never separates neighbours). Grows the cell when the window
    /// would need more than max(4N, 4096) cells.
    void build(std::span<const double> xy, double width, double height, double min_cell, ThreadPool* pool = nullptr);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    /// Particle ids of cell c are order()[cell_start()[c] … cell_start()[c + 1]), ascending.
    std::span<const std::uint32_t> order() const { return order_; }
    std::span<const std::uint32_t> cell_start() const { return start_; }

private:
    int nx_ = 0, ny_ = 0;
    double cell_ = 0.0;
    std::vector<std::uint32_t> order_, start_, cell_of_;
};

} // namespace vbx
