#include "grid.h"

#include "constants.h"
#include "kernels.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace vbx {

void UniformGrid::build(std::span<const double> xy, double min_cell, ThreadPool* pool,
                        std::span<const std::uint32_t> placing) {
    const std::size_t n = xy.size() / 2;
    const std::size_t tasks =
        pool ? std::min<std::size_t>(pool->threads(), std::max<std::size_t>(1, n / kChunkGrain)) : 1;
    // fn(task, begin, end) over [0, n), split by what `site` learnt of the threads' speeds.
    auto run = [&](const void* site, auto&& fn) {
        if (tasks > 1)
            pool->run_split(site, n, tasks, [&](std::size_t t, std::size_t begin, std::size_t end) {
                with_kernels([&] { fn(t, begin, end); });
            });
        else
            with_kernels([&] { fn(std::size_t{0}, std::size_t{0}, n); });
    };
    static const char box_site = 0, bin_site = 0, sort_site = 0;

    // Bounding box of the centres (min and max are exact, so any split gives the same box).
    std::vector<double> box(4 * tasks);
    run(&box_site, [&](std::size_t t, std::size_t begin, std::size_t end) {
        double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
        for (std::size_t i = begin; i < end; ++i) {
            const double x = xy[2 * i], y = xy[2 * i + 1];
            lx = x < lx ? x : lx;
            hx = x > hx ? x : hx;
            ly = y < ly ? y : ly;
            hy = y > hy ? y : hy;
        }
        box[4 * t] = lx, box[4 * t + 1] = ly, box[4 * t + 2] = hx, box[4 * t + 3] = hy;
    });
    double lx = 0.0, ly = 0.0, hx = 0.0, hy = 0.0;
    for (std::size_t t = 0; t < tasks; ++t) {
        lx = t == 0 ? box[0] : std::min(lx, box[4 * t]);
        ly = t == 0 ? box[1] : std::min(ly, box[4 * t + 1]);
        hx = t == 0 ? box[2] : std::max(hx, box[4 * t + 2]);
        hy = t == 0 ? box[3] : std::max(hy, box[4 * t + 3]);
    }
    if (!(hx >= lx && hy >= ly)) lx = ly = hx = hy = 0.0; // empty, or NaN: one cell
    const double w = std::min(hx - lx, 1e12), h = std::min(hy - ly, 1e12);
    const double max_cells = std::max(kMinGridCells, kGridCellsPerCircle * static_cast<double>(n));
    if (margin_ > 0.0) min_cell /= 1.0 - 2.0 * margin_;
    cell_ = std::max({min_cell, std::sqrt((w + min_cell) * (h + min_cell) / max_cells), 1e-9});
    if (margin_ > 0.0) { // the origin on a multiple of the cell (the box grows by less than one)
        lx = std::floor(lx / cell_) * cell_;
        ly = std::floor(ly / cell_) * cell_;
    }
    x0_ = lx;
    y0_ = ly;
    nx_ = std::max(1, static_cast<int>(w / cell_) + 1);
    ny_ = std::max(1, static_cast<int>(h / cell_) + 1);
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    const double inv = 1.0 / cell_;

    // Counting sort by cell, stable in particle id: bin (parallel), count, prefix-sum, place.
    cell_of_.resize(n);
    const double max_x = static_cast<double>(nx_ - 1), max_y = static_cast<double>(ny_ - 1);
    const double margin = margin_;
    const bool keep = margin > 0.0 && cell_ == last_cell_ && lx == last_x0_ && ly == last_y0_ && last_cx_.size() == n;
    const bool same_grid = keep && nx_ == last_nx_ && ny_ == last_ny_ && order_.size() == n;
    if (margin > 0.0) last_cx_.resize(n), last_cy_.resize(n);
    std::vector<std::uint8_t> moved(tasks, 0); // per task: a circle changed cell
    // Members and arrays come in as locals, the arrays as `restrict`: then the loop has no
    // store that may alias a load, and it is compiled to vectors.
    const int nx = nx_, ny = ny_;
    std::int32_t* __restrict const last_x = last_cx_.data();
    std::int32_t* __restrict const last_y = last_cy_.data();
    std::uint32_t* __restrict const cell_of = cell_of_.data();
    const double* __restrict const at = xy.data();
    // Centre i in cell units, clamped as comparisons (minsd/maxsd): rounding at the box's edge,
    // or a NaN, must not index outside the grid.
    const auto place = [=](std::size_t i, double& fx, double& fy) {
        fx = (at[2 * i] - lx) * inv, fy = (at[2 * i + 1] - ly) * inv;
        fx = fx > 0.0 ? fx : 0.0;
        fy = fy > 0.0 ? fy : 0.0;
        fx = fx < max_x ? fx : max_x;
        fy = fy < max_y ? fy : max_y;
    };
    run(&bin_site, [&, nx, ny, last_x, last_y, cell_of](std::size_t t, std::size_t begin, std::size_t end) {
        if (keep) { // the last cell while within the margin of it (and in the grid)
            int changed = 0;
            for (std::size_t i = begin; i < end; ++i) {
                double fx, fy;
                place(i, fx, fy);
                const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
                const int lcx = last_x[i], lcy = last_y[i];
                const double ex = lcx, ey = lcy;
                const int stay = (lcx < nx) & (lcy < ny) & (fx >= ex - margin) & (fx < ex + 1.0 + margin) &
                                 (fy >= ey - margin) & (fy < ey + 1.0 + margin);
                const int kx = stay ? lcx : cx, ky = stay ? lcy : cy;
                changed |= (kx != lcx) | (ky != lcy);
                last_x[i] = kx, last_y[i] = ky;
                cell_of[i] = static_cast<std::uint32_t>(ky * nx + kx);
            }
            moved[t] = changed != 0;
            return;
        }
        for (std::size_t i = begin; i < end; ++i) {
            double fx, fy;
            place(i, fx, fy);
            const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
            if (margin > 0.0) last_x[i] = cx, last_y[i] = cy;
            cell_of[i] = static_cast<std::uint32_t>(cy * nx + cx);
        }
    });
    last_cell_ = cell_, last_x0_ = lx, last_y0_ = ly, last_nx_ = nx_, last_ny_ = ny_;
    // No circle changed cell in the same grid: the last build's order and cell starts stand (a
    // pile at rest re-sorts nothing).
    if (same_grid && std::find(moved.begin(), moved.end(), 1) == moved.end()) return;
    ++sorts_;
    // Counting sort, stable in id. Each task sorts its own range of cells: it reads every
    // circle's cell but counts and places only those in its range, and counts the circles in
    // the cells below the range for its offset, so no task waits for another and the result
    // is the one-task result for any split. The ranges hold about equal numbers of circles by
    // the last sort's cell starts when the grid has kept its size, else equal numbers of cells.
    // (Per-task counts over all cells, summed across tasks, cost what they saved: with up to 4
    // cells a circle each task's counts cover 4N cells; docs/performance.md.) Below
    // kSortSplitCircles one task sorts: the reads of every cell by each task cost more than
    // the split saves.
    const std::size_t sort_tasks = n >= kSortSplitCircles ? tasks : 1;
    std::vector<std::uint32_t> bound(sort_tasks + 1, static_cast<std::uint32_t>(cells));
    const bool balanced = start_.size() == cells + 1 && order_.size() == n;
    // With one task a thread the ranges follow the threads' speeds at this stage (run_parts).
    const bool by_speed = sort_tasks > 1 && sort_tasks == pool->threads();
    const std::vector<std::size_t> split = by_speed ? pool->split(&sort_site, n) : std::vector<std::size_t>{};
    const auto circles_below = [&](std::size_t t) { return by_speed ? split[t] : t * n / sort_tasks; };
    for (std::size_t t = 0; t < sort_tasks; ++t)
        bound[t] = balanced ? static_cast<std::uint32_t>(
                                  std::lower_bound(start_.begin(), start_.end() - 1, circles_below(t)) - start_.begin())
                            : static_cast<std::uint32_t>(t * cells / sort_tasks);
    start_.resize(cells + 1);
    order_.resize(n);
    std::uint32_t* __restrict const start = start_.data();
    std::uint32_t* __restrict const order = order_.data();
    // start[c] counts cell c, then holds the end of cell c; the circles are placed from the
    // last index (or the last of `placing`) down, each just before the cell's end so far, which
    // leaves start[c] at the cell's beginning and each cell in index (or `placing`) order, with
    // no cursor array to copy.
    // A single task sorts all cells and skips the range tests.
    const auto sort_cells = [=, &bound](std::size_t t, auto all_cells) {
        constexpr bool whole = decltype(all_cells)::value;
        const std::uint32_t lo = bound[t], width = bound[t + 1] - lo;
        const auto mine = [=](std::uint32_t c) { return whole || c - lo < width; };
        std::fill(start + lo, start + lo + width, 0u);
        std::uint32_t below = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t c = cell_of[i];
            if constexpr (!whole) below += c < lo;
            if (mine(c)) ++start[c];
        }
        for (std::uint32_t c = lo, end = below; c < lo + width; ++c) start[c] = end += start[c];
        const std::uint32_t* __restrict const visit = placing.data();
        for (std::size_t r = n; r-- > 0;) {
            const std::uint32_t i = visit ? visit[r] : static_cast<std::uint32_t>(r);
            const std::uint32_t c = cell_of[i];
            if (mine(c)) order[--start[c]] = i;
        }
    };
    if (sort_tasks > 1) {
        std::vector<std::size_t> sizes(sort_tasks);
        for (std::size_t t = 0; t < sort_tasks; ++t) sizes[t] = circles_below(t + 1) - circles_below(t);
        pool->run_parts(balanced ? &sort_site : nullptr, sizes, // ranges of cells: nothing to learn
                        [&](std::size_t t) { with_kernels([&] { sort_cells(t, std::false_type{}); }); });
    } else
        with_kernels([&] { sort_cells(0, std::true_type{}); });
    start_[cells] = static_cast<std::uint32_t>(n);
}

void UniformGrid::renumber() {
    const std::size_t n = order_.size();
    auto move = [&](auto& v) {
        if (v.size() != n) return;
        std::remove_reference_t<decltype(v)> moved(n);
        for (std::size_t k = 0; k < n; ++k) moved[k] = v[order_[k]];
        v.swap(moved);
    };
    move(cell_of_);
    move(last_cx_);
    move(last_cy_);
    for (std::size_t k = 0; k < n; ++k) order_[k] = static_cast<std::uint32_t>(k);
}

std::vector<int> row_blocks(const UniformGrid& g, int first, int step, ThreadPool& pool, const void* site,
                            std::vector<std::size_t>* sizes) {
    const auto start = g.cell_start();
    const int nx = g.nx();
    auto count = [&](int y) {
        return start[static_cast<std::size_t>(y + 1) * nx] - start[static_cast<std::size_t>(y) * nx];
    };
    std::size_t total = 0;
    for (int y = first; y < g.ny(); y += step) total += count(y);
    const std::vector<std::size_t> targets = pool.split(site, total);
    const std::size_t parts = targets.size() - 1;
    std::vector<int> out;
    out.reserve(2 * parts);
    if (sizes) sizes->assign(parts, 0);
    int y = first;
    std::size_t seen = 0;
    for (std::size_t k = 0; k < parts; ++k) {
        const int y0 = y;
        const std::size_t before = seen;
        while (y < g.ny() && (k + 1 == parts || seen + count(y) / 2 < targets[k + 1])) seen += count(y), y += step;
        out.push_back(y0);
        out.push_back(y);
        if (sizes) (*sizes)[k] = seen - before;
    }
    return out; // pairs [begin, end) of row numbers, stepping by `step`; one a thread, maybe empty
}

} // namespace vbx
