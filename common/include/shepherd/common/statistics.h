// Statistics as R's stats package computes them (the ones irace 3.5 and the report use):
// distribution functions, the Friedman test with the Conover post-hoc, the paired Wilcoxon
// signed-rank test and the (unpaired) Wilcoxon rank-sum test. The race's elimination step built on them is shepherd/engine/elimination.h.
//
// Pure functions, thread-safe. Matrices are row-major vectors of rows (one row per instance,
// one column per configuration); callers pass only complete rows.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace shepherd {

// Regularized lower incomplete gamma P(a, x) and upper Q(a, x) = 1 - P(a, x); a > 0, x >= 0.
double RegularizedGammaP(double a, double x);
double RegularizedGammaQ(double a, double x);
// Regularized incomplete beta I_x(a, b); a, b > 0, 0 <= x <= 1.
double RegularizedBeta(double x, double a, double b);

// P(X > x) for X ~ chi-square with `df` degrees of freedom (R: pchisq(x, df, lower = FALSE)).
double ChiSquareUpperTail(double x, double df);
// P(T <= t) for Student's t with `df` degrees of freedom (R: pt(t, df)).
double StudentTCdf(double t, double df);
// The p-quantile of Student's t (R: qt(p, df)); 0 < p < 1.
double StudentTQuantile(double p, double df);
// P(Z <= z) for the standard normal (R: pnorm(z)).
double NormalCdf(double z);
// P(V <= v) for the exact signed-rank statistic of n untied observations (R: psignrank).
double SignRankCdf(double v, int n);

// The p-quantile of x (R: quantile(x, p), its default type 7: linear between order statistics
// at 1 + (n - 1) p, with R's arithmetic); 0 <= p <= 1, x not empty. p = 0.5 is R's median():
// the middle value, or half the sum of the two middle ones, to the bit.
double Quantile(std::vector<double> x, double p);

// Ranks within one row, ties getting the average rank (R: rank(x)), 1-based.
std::vector<double> AverageRanks(const std::vector<double>& row);

struct FriedmanResult {
  double statistic = 0.0;  // chi-square statistic, corrected for ties (NaN if all rows tie)
  double p_value = 1.0;    // NaN when the statistic is NaN
  std::vector<double> rank_sums;  // one per column
  // Conover's critical difference of rank sums at the given confidence:
  // qt(1 - alpha/2, (n-1)(k-1)) * sqrt(2 (n A - sum R^2) / ((n-1)(k-1))).
  double critical_difference = 0.0;
};
// Friedman's test over rows x k columns (k >= 2, rows >= 1).
FriedmanResult FriedmanTest(const std::vector<std::vector<double>>& rows, double confidence);

// FriedmanTest row by row: Result() after AddRow of some rows is FriedmanTest of those rows, to
// the bit (its sums are of multiples of 1/4 far below 2^50, so exact in any order). For a
// caller whose matrix grows by rows (a race adds one a step) and keeps its columns. Not
// thread-safe; reuses its buffers from row to row.
class FriedmanSums {
 public:
  // Forgets the rows; the next ones have k columns.
  void Reset(size_t k);
  void AddRow(const std::vector<double>& row);  // row.size() == k
  size_t rows() const { return rows_; }
  // Per column, the sum of its AverageRanks over the rows added (0 before any).
  const std::vector<double>& rank_sums() const { return rank_sums_; }
  FriedmanResult Result(double confidence) const;

 private:
  size_t rows_ = 0;
  std::vector<double> rank_sums_;
  double sum_squared_ranks_ = 0.0;  // A
  double ties_ = 0.0;               // sum over rows and tie groups of (t^3 - t)
  std::vector<std::pair<double, size_t>> sorted_;
  std::vector<double> ranks_;
};

struct WilcoxonResult {
  double statistic = 0.0;   // V: sum of the ranks of the positive differences
  double p_value = 1.0;     // two-sided
  bool exact = false;       // exact distribution (n < 50, no ties, no zeros) or normal approx
  // Sign of R's (pseudo)median estimate of x - y: exact case the median of the Walsh averages,
  // normal case the sign of the continuity-corrected z (the root uniroot would find has the
  // sign of z, the statistic being monotone in the shift).
  double estimate = 0.0;
};
// Paired two-sided Wilcoxon signed-rank test of x - y (R: wilcox.test(x, y, paired = TRUE,
// conf.int = TRUE)). Requires at least one non-zero difference.
WilcoxonResult WilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y);

struct RankSumResult {
  double statistic = 0.0;  // W: the rank sum of x minus nx (nx + 1) / 2 (R's W)
  double p_value = 1.0;    // one-sided, alternative "x is stochastically less than y"
  // Exact distribution (nx < 50, ny < 50 and no ties, as R decides) or the normal
  // approximation with the ties correction of the variance and a continuity correction.
  bool exact = false;
};
// Wilcoxon rank-sum (Mann-Whitney) test, one-sided: are x's values lower than y's?
// (R: wilcox.test(x, y, alternative = "less")). Requires x and y non-empty.
RankSumResult RankSumLess(const std::vector<double>& x, const std::vector<double>& y);
// P(W <= w) for the exact rank-sum statistic of samples of nx and ny untied values (R: pwilcox).
double RankSumCdf(double w, int nx, int ny);

}  // namespace shepherd
