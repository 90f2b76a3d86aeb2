// The elimination step of one race of Iterated F-race (irace 3.5's aux_friedman), built on
// the Friedman, Conover and Wilcoxon tests of shepherd/common/statistics.h.
//
// A pure function, thread-safe.
#pragma once

#include <vector>

#include "shepherd/common/statistics.h"

namespace shepherd::engine {

// One elimination test of a race (irace's aux_friedman): `rows` holds the results of the
// alive configurations only (columns). With two columns: if one is no worse on every row,
// the other is dropped; otherwise the Wilcoxon test drops the one the estimate ranks second
// when p < 1 - confidence. With more: Friedman; if p < 1 - confidence, keep the best rank sum
// and those within the Conover critical difference of it (in rank-sum order, stopping at the
// first outside). Returns which columns survive and the index of the best column.
struct RaceTestResult {
  std::vector<bool> survives;
  int best = 0;
  bool dropped_any = false;
  double p_value = 1.0;
};
RaceTestResult RaceTest(const std::vector<std::vector<double>>& rows, double confidence);
// RaceTest's decision for more than two columns, from the Friedman test of its rows (a caller
// that accumulates the test row by row, FriedmanSums, decides with this).
RaceTestResult FriedmanElimination(const FriedmanResult& friedman, double confidence);

}  // namespace shepherd::engine
