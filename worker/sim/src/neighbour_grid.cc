#include "neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace shepherd::sim {

NeighbourGrid::NeighbourGrid(double extent, double reach) {
  // A 3 x 3 block of cells holds every robot a robot can see or touch. Half-range cells (a
  // 5 x 5 block, 30% less area) measured 8% more instructions: the cell loops cost more than
  // the distance tests they save (docs/simulator.md). Two cells pair up if their nearest
  // points are within reach.
  cell_ = reach;
  const int span = static_cast<int>(std::ceil(reach / cell_));
  for (int dy = 0; dy <= span; ++dy) {
    for (int dx = -span; dx <= span; ++dx) {
      if (dy == 0 && dx <= 0) continue;  // the cell itself, and the backward half
      const double gx = std::max(0, std::abs(dx) - 1) * cell_;
      const double gy = std::max(0, std::abs(dy) - 1) * cell_;
      if (gx * gx + gy * gy <= reach * reach) forward_cells_.push_back({dx, dy});
    }
  }
  width_ = height_ = std::max(1, static_cast<int>(std::ceil(2.0 * extent / cell_)));
  origin_x_ = origin_y_ = -0.5 * width_ * cell_;
  cell_range_.assign(static_cast<std::size_t>(width_) * height_, {0, 0});
}

void NeighbourGrid::Build(std::span<const Vec2> positions) {
  const int n = static_cast<int>(positions.size());
  cell_items_.resize(positions.size());
  keys_.resize(positions.size());
  occupied_.reserve(positions.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    const int cx = std::clamp(static_cast<int>((p.x - origin_x_) / cell_), 0, width_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y - origin_y_) / cell_), 0, height_ - 1);
    keys_[i] = static_cast<std::uint64_t>(cy * width_ + cx) << 32 | static_cast<std::uint32_t>(i);
  }
  // Robot ids sorted by cell, increasing inside a cell (a total order, so the neighbour order is
  // deterministic): one integer key (cell, id) each; insertion sort for a few robots (fewer
  // instructions than std::sort's indirect comparisons at 15 robots). Only occupied cells are
  // touched: the grid may have many more cells than robots (cells of the rays' reach,
  // sensors.cc), and a pass over every cell per step cost more than the pairs at 15 robots.
  if (n <= 32) {
    for (int a = 1; a < n; ++a) {
      const std::uint64_t key = keys_[a];
      int b = a;
      for (; b > 0 && keys_[b - 1] > key; --b) keys_[b] = keys_[b - 1];
      keys_[b] = key;
    }
  } else {
    std::sort(keys_.begin(), keys_.end());
  }
  for (int a = 0; a < n; ++a) cell_items_[a] = static_cast<int>(keys_[a] & 0xffffffffu);
  for (int c : occupied_) cell_range_[c] = {0, 0};
  occupied_.clear();
  for (int a = 0; a < n;) {
    const int c = static_cast<int>(keys_[a] >> 32);
    int b = a + 1;
    while (b < n && static_cast<int>(keys_[b] >> 32) == c) ++b;
    cell_range_[c] = {a, b};
    occupied_.push_back(c);
    a = b;
  }
}

}  // namespace shepherd::sim
