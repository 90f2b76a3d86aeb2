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
  cell_start_.assign(static_cast<std::size_t>(width_) * height_ + 1, 0);
}

void NeighbourGrid::Build(std::span<const Vec2> positions) {
  const int n = static_cast<int>(positions.size());
  cell_of_robot_.resize(positions.size());
  cell_items_.resize(positions.size());
  // Counting sort of robot ids by cell: ids stay in increasing order inside a cell, so the
  // neighbour order is deterministic.
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    const int cx = std::clamp(static_cast<int>((p.x - origin_x_) / cell_), 0, width_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y - origin_y_) / cell_), 0, height_ - 1);
    cell_of_robot_[i] = cy * width_ + cx;
    ++cell_start_[cell_of_robot_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // cell_start_[c] is now where cell c begins; fill using a moving cursor per cell, kept in
  // cell_start_[c] itself and restored afterwards.
  for (int i = 0; i < n; ++i) cell_items_[cell_start_[cell_of_robot_[i]]++] = i;
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

}  // namespace shepherd::sim
