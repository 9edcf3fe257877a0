#pragma once
// A dense grid of cubic cells over a box of particles; cells hold particle indices in index order.
// The list build (neighbour_lists.cpp) and the spatial order use it; a cavity split over ranks
// (solver/cavity_slabs.h) plans the same grid from the whole cavity's box and count, so that every
// rank files each particle in the cell the serial run would.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/vec3.h"

namespace pdamp {

struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0;
  long long nx = 1, ny = 1, nz = 1;
  std::vector<int> start;  // CSR: particles of cell c are index[start[c] .. start[c+1])
  std::vector<int> index;

  long long coord(double v, double o, long long n) const {
    return std::clamp(static_cast<long long>(std::floor((v - o) / cell)), 0LL, n - 1);
  }
  long long cell_of(const Vec3& x) const {
    return coord(x.x(), origin.x(), nx) + nx * (coord(x.y(), origin.y(), ny) + ny * coord(x.z(), origin.z(), nz));
  }
  /// The cell's layer: cells are numbered x fastest, so a layer of constant z is a run of cells.
  long long layer_of(const Vec3& x) const { return coord(x.z(), origin.z(), nz); }

  /// The grid of `count` particles in the box [lo, hi], cells of `cell_size` or larger.
  void plan(const Vec3& lo, const Vec3& hi, size_t count, double cell_size) {
    origin = lo;
    cell = cell_size;
    // Bound the cell count so a few scattered particles cannot ask for a huge grid.
    const double max_cells_per_axis = std::cbrt(8.0 * static_cast<double>(count)) + 1.0;
    for (int d = 0; d < 3; ++d) {
      const double extent = hi[d] - lo[d];
      if (extent / cell > max_cells_per_axis * 4) cell = extent / (max_cells_per_axis * 4);
    }
    nx = std::max(1LL, static_cast<long long>((hi.x() - lo.x()) / cell) + 1);
    ny = std::max(1LL, static_cast<long long>((hi.y() - lo.y()) / cell) + 1);
    nz = std::max(1LL, static_cast<long long>((hi.z() - lo.z()) / cell) + 1);
  }

  void build(const std::vector<Vec3>& x, double cell_size) {
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const Vec3& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    plan(lo, hi, x.size(), cell_size);
    start.assign(static_cast<size_t>(nx * ny * nz) + 1, 0);
    std::vector<long long> cells(x.size());
    for (size_t k = 0; k < x.size(); ++k) {
      cells[k] = cell_of(x[k]);
      ++start[static_cast<size_t>(cells[k]) + 1];
    }
    for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    index.resize(x.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < x.size(); ++k)
      index[static_cast<size_t>(fill[static_cast<size_t>(cells[k])]++)] = static_cast<int>(k);
  }
};

}  // namespace pdamp
