// A uniform grid of robot centres for neighbour queries: every unordered pair of robots that
// may be within `reach` of each other is visited once, in an order that depends only on the
// positions (so every floating-point sum over neighbours is deterministic). Private to
// shepherd_sim; the sensors rebuild it at each control step.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "shepherd/control_interface/geometry.h"

namespace shepherd::sim {

class NeighbourGrid {
 public:
  // Cells `reach` wide covering the square of half-width `extent` around the origin (robots
  // outside are put in the border cells).
  NeighbourGrid(double extent, double reach);

  // Sorts the robots (ids = indexes of `positions`) into their cells. Allocates only when
  // there are more robots than at the last call (occupied_ grows to the robot count).
  void Build(std::span<const Vec2> positions);

  // Calls visit(i, j) for each pair of robots in cells that may be within reach: a cell with
  // itself, then with its "forward" neighbours. Defined here so that the visitor inlines.
  template <typename Visit>
  void ForEachPair(Visit&& visit) const;

 private:
  double origin_x_ = 0.0, origin_y_ = 0.0, cell_ = 1.0;
  int width_ = 1, height_ = 1;
  std::vector<std::array<int, 2>> cell_range_;  // per cell: [begin, end) in cell_items_
  std::vector<int> cell_items_;                 // robot ids sorted by cell
  std::vector<std::uint64_t> keys_;             // scratch of Build: (cell << 32 | id)
  std::vector<int> occupied_;                   // the cells with robots, in increasing order
  std::vector<std::array<int, 2>> forward_cells_;  // (dx, dy) of the cells a cell pairs with
};

template <typename Visit>
void NeighbourGrid::ForEachPair(Visit&& visit) const {
  // Occupied cells in increasing order: the order of a pass over every cell, without the empty ones.
  for (const int ci : occupied_) {
    const int cy = ci / width_, cx = ci % width_;
    const auto [begin, end] = cell_range_[ci];
    for (int a = begin; a < end; ++a) {
      for (int b = a + 1; b < end; ++b) visit(cell_items_[a], cell_items_[b]);
    }
    for (const auto& [dx, dy] : forward_cells_) {
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || x >= width_ || y >= height_) continue;
      const auto [other_begin, other_end] = cell_range_[y * width_ + x];
      for (int a = begin; a < end; ++a) {
        for (int b = other_begin; b < other_end; ++b) visit(cell_items_[a], cell_items_[b]);
      }
    }
  }
}

}  // namespace shepherd::sim
