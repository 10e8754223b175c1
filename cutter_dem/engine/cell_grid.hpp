#pragma once
// A uniform grid of square cells over the particles' bounding box; particles are stored sorted
// by cell (row-major), so the particles of cell c are the slots [start[c], start[c+1]).
#include <algorithm>
#include <cstdint>
#include <vector>

namespace drillsim::dem {

struct CellGrid {
  double x0 = 0, y0 = 0, h = 1;  // origin and cell size, m
  long nx = 1, ny = 1;
  std::vector<std::uint32_t> start;  // nx*ny + 1 entries
  long cell_x(double x) const { return std::clamp(static_cast<long>((x - x0) / h), 0L, nx - 1); }
  long cell_y(double y) const { return std::clamp(static_cast<long>((y - y0) / h), 0L, ny - 1); }
};

}  // namespace drillsim::dem
