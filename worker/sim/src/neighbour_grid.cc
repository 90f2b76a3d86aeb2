#include "neighbour_grid.h"

#include <algorithm>
#include <cmath>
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
  cell_of_robot_.resize(positions.size());
  cell_items_.resize(positions.size());
  occupied_.reserve(positions.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    const int cx = std::clamp(static_cast<int>((p.x - origin_x_) / cell_), 0, width_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y - origin_y_) / cell_), 0, height_ - 1);
    cell_of_robot_[i] = cy * width_ + cx;
    cell_items_[i] = i;
  }
  // Robot ids sorted by cell, increasing inside a cell (a total order, so the neighbour order is
  // deterministic). Only occupied cells are touched: the grid may have many more cells than
  // robots (cells of the rays' reach, sensors.cc), and a pass over every cell per step cost more
  // than the pairs at 15 robots.
  std::sort(cell_items_.begin(), cell_items_.end(), [this](int a, int b) {
    return cell_of_robot_[a] != cell_of_robot_[b] ? cell_of_robot_[a] < cell_of_robot_[b] : a < b;
  });
  for (int c : occupied_) cell_range_[c] = {0, 0};
  occupied_.clear();
  for (int a = 0; a < n;) {
    const int c = cell_of_robot_[cell_items_[a]];
    int b = a + 1;
    while (b < n && cell_of_robot_[cell_items_[b]] == c) ++b;
    cell_range_[c] = {a, b};
    occupied_.push_back(c);
    a = b;
  }
}

}  // namespace shepherd::sim
