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
    /// Bin 2D centres (x0 y0 x1 y1 …) into cells of at least `min_cell` over the centres'
    /// bounding box (a pile fills a fraction of its window: fewer cells to clear and walk).
    /// Grows the cell when the box would need more than max(4N, 4096) cells.
    /// `placing` (empty, or a permutation of the circles): circles of one cell are in its order
    /// instead of by index, so that a caller that has renumbered its circles (renumber()) and
    /// passes them in order of id keeps the order of ids.
    void build(std::span<const double> xy, double min_cell, ThreadPool* pool = nullptr,
               std::span<const std::uint32_t> placing = {});

    /// The caller has moved circle order()[k] to index k (its arrays now in grid order): the
    /// grid's memory of each circle's cell moves with it, and order() becomes 0, 1, 2, … .
    void renumber();

    /// From the next build on, each circle stays in the cell it had at the last build while its
    /// centre is within `margin` (a fraction of a cell) outside it. Cells are then
    /// min_cell/(1 − 2·margin) wide, so that touching circles still sit in the same or adjacent
    /// cells, and the grid's origin is a multiple of the cell, so that it stays put while the
    /// box of the centres moves. A build with another cell size, origin or count of circles
    /// bins afresh; one in which no circle changes cell keeps the last order as it is.
    void keep_cells(double margin) { margin_ = margin; }

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    double origin_x() const { return x0_; }
    double origin_y() const { return y0_; }
    /// Indices of cell c are order()[cell_start()[c] … cell_start()[c + 1]), ascending (in
    /// `placing` order when build() had one).
    std::span<const std::uint32_t> order() const { return order_; }
    std::span<const std::uint32_t> cell_start() const { return start_; }
    /// How many builds have sorted the circles afresh: while it stays the same, so do order()
    /// and cell_start().
    std::uint64_t sorts() const { return sorts_; }

private:
    int nx_ = 0, ny_ = 0;
    double cell_ = 0.0, x0_ = 0.0, y0_ = 0.0;
    std::vector<std::uint32_t> order_, start_, cell_of_;
    double margin_ = 0.0;
    std::vector<std::int32_t> last_cx_, last_cy_; // per id, the cell of the last build
    double last_cell_ = 0.0, last_x0_ = 0.0, last_y0_ = 0.0;
    int last_nx_ = 0, last_ny_ = 0;
    std::uint64_t sorts_ = 0;
};

/// Rows first, first + step, … split into one block a thread by circles, as `site` learnt
/// of the threads' speeds (ThreadPool::split; piles fill few rows): pairs [begin, end) of row
/// numbers, stepping by `step`, maybe empty, and each block's circles in `sizes`. Which block a
/// row lands in never changes a result: rows are independent within a stage.
std::vector<int> row_blocks(const UniformGrid& g, int first, int step, ThreadPool& pool, const void* site = nullptr,
                            std::vector<std::size_t>* sizes = nullptr);

} // namespace vbx
