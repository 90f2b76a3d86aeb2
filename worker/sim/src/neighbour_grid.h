// A uniform grid of robot centres for neighbour queries: every unordered pair of robots that
// may be within `reach` of each other is visited once, in an order that depends only on the
// positions (so every floating-point sum over neighbours is deterministic). Private to
// shepherd_sim; the sensors rebuild it at each control step.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "shepherd/sim/geometry.h"

namespace shepherd::sim {

class NeighbourGrid {
 public:
  // Cells `reach` wide covering the square of half-width `extent` around the origin (robots
  // outside are put in the border cells).
  NeighbourGrid(double extent, double reach);

  // Sorts the robots (ids = indexes of `positions`) into their cells. Allocates only when
  // there are more robots than at the last call.
  void Build(std::span<const Vec2> positions);

  // Calls visit(i, j) for each pair of robots in cells that may be within reach: a cell with
  // itself, then with its "forward" neighbours. Defined here so that the visitor inlines.
  template <typename Visit>
  void ForEachPair(Visit&& visit) const;

 private:
  double origin_x_ = 0.0, origin_y_ = 0.0, cell_ = 1.0;
  int width_ = 1, height_ = 1;
  std::vector<int> cell_of_robot_;
  std::vector<int> cell_start_;  // size cells + 1
  std::vector<int> cell_items_;  // robot ids sorted by cell
  std::vector<std::array<int, 2>> forward_cells_;  // (dx, dy) of the cells a cell pairs with
};

template <typename Visit>
void NeighbourGrid::ForEachPair(Visit&& visit) const {
  for (int cy = 0; cy < height_; ++cy) {
    for (int cx = 0; cx < width_; ++cx) {
      const int ci = cy * width_ + cx;
      const int begin = cell_start_[ci], end = cell_start_[ci + 1];
      if (begin == end) continue;
      for (int a = begin; a < end; ++a) {
        for (int b = a + 1; b < end; ++b) visit(cell_items_[a], cell_items_[b]);
      }
      for (const auto& [dx, dy] : forward_cells_) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || x >= width_ || y >= height_) continue;
        const int cj = y * width_ + x;
        for (int a = begin; a < end; ++a) {
          for (int b = cell_start_[cj]; b < cell_start_[cj + 1]; ++b) {
            visit(cell_items_[a], cell_items_[b]);
          }
        }
      }
    }
  }
}

}  // namespace shepherd::sim
