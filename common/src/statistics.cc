#include "shepherd/common/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/gamma.hpp>

namespace shepherd {
namespace {

// Boost.Math with errors as NaN / infinity (never an exception across this file's functions).
using NoThrow = boost::math::policies::policy<
    boost::math::policies::domain_error<boost::math::policies::ignore_error>,
    boost::math::policies::pole_error<boost::math::policies::ignore_error>,
    boost::math::policies::overflow_error<boost::math::policies::ignore_error>,
    boost::math::policies::evaluation_error<boost::math::policies::ignore_error>>;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double RegularizedGammaP(double a, double x) {
  if (x <= 0.0) return 0.0;
  return boost::math::gamma_p(a, x, NoThrow());
}

double RegularizedGammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  return boost::math::gamma_q(a, x, NoThrow());
}

double RegularizedBeta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return boost::math::ibeta(a, b, x, NoThrow());
}

double ChiSquareUpperTail(double x, double df) {
  if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  return RegularizedGammaQ(0.5 * df, 0.5 * x);
}

double StudentTCdf(double t, double df) {
  if (std::isnan(t) || !(df > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return boost::math::cdf(boost::math::students_t_distribution<double, NoThrow>(df), t);
}

double StudentTQuantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return boost::math::quantile(boost::math::students_t_distribution<double, NoThrow>(df), p);
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

namespace {
// Number of subsets of {1..n} with each rank sum s, for s in 0..n(n+1)/2.
std::vector<double> SignRankCounts(int n) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> counts(max_sum + 1, 0.0);
  counts[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    for (int s = k * (k + 1) / 2; s >= k; --s) counts[s] += counts[s - k];
  }
  return counts;
}
}  // namespace

double SignRankCdf(double v, int n) {
  const std::vector<double> counts = SignRankCounts(n);
  const int max_sum = n * (n + 1) / 2;
  const double limit = std::floor(v + 1e-7);
  if (limit < 0) return 0.0;
  if (limit >= max_sum) return 1.0;
  double below = 0.0;
  for (int s = 0; s <= static_cast<int>(limit); ++s) below += counts[s];
  return below / std::ldexp(1.0, n);
}

std::vector<double> AverageRanks(const std::vector<double>& row) {
  const size_t n = row.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return row[a] < row[b]; });
  std::vector<double> ranks(n);
  size_t i = 0;
  while (i < n) {
    size_t j = i;
    while (j + 1 < n && row[order[j + 1]] == row[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t m = i; m <= j; ++m) ranks[order[m]] = average;
    i = j + 1;
  }
  return ranks;
}

namespace {
// AverageRanks(row) into `ranks`, with `sorted` as scratch (both reused from row to row); adds
// the row's t^3 - t of each tie group to `ties`, in increasing order of value. Ties get one average
// rank whatever their order, so sorting (value, index) pairs gives AverageRanks' ranks; a row
// with a NaN (no order) goes through AverageRanks itself.
void RankRow(const std::vector<double>& row, std::vector<std::pair<double, size_t>>& sorted,
             std::vector<double>& ranks, double& ties) {
  const size_t n = row.size();
  ranks.resize(n);
  const bool has_nan = std::any_of(row.begin(), row.end(), [](double v) { return std::isnan(v); });
  if (has_nan) {
    ranks = AverageRanks(row);
    std::vector<double> by_rank = ranks;
    std::sort(by_rank.begin(), by_rank.end());
    for (size_t i = 0; i < by_rank.size();) {
      size_t j = i;
      while (j < by_rank.size() && by_rank[j] == by_rank[i]) ++j;
      const double t = static_cast<double>(j - i);
      ties += t * t * t - t;
      i = j;
    }
    return;
  }
  sorted.resize(n);
  for (size_t c = 0; c < n; ++c) sorted[c] = {row[c], c};
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && sorted[j + 1].first == sorted[i].first) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t m = i; m <= j; ++m) ranks[sorted[m].second] = average;
    const double t = static_cast<double>(j - i + 1);
    ties += t * t * t - t;
    i = j + 1;
  }
}
}  // namespace

void FriedmanSums::Reset(size_t k) {
  rows_ = 0;
  rank_sums_.assign(k, 0.0);
  sum_squared_ranks_ = 0.0;
  ties_ = 0.0;
}

void FriedmanSums::AddRow(const std::vector<double>& row) {
  RankRow(row, sorted_, ranks_, ties_);
  for (size_t c = 0; c < rank_sums_.size(); ++c) {
    rank_sums_[c] += ranks_[c];
    sum_squared_ranks_ += ranks_[c] * ranks_[c];
  }
  ++rows_;
}

FriedmanResult FriedmanSums::Result(double confidence) const {
  FriedmanResult result;
  const double n = static_cast<double>(rows_);
  const double k = static_cast<double>(rank_sums_.size());
  result.rank_sums = rank_sums_;
  double deviation = 0.0, sum_rank_sums_squared = 0.0;
  for (double rs : result.rank_sums) {
    deviation += (rs - n * (k + 1.0) / 2.0) * (rs - n * (k + 1.0) / 2.0);
    sum_rank_sums_squared += rs * rs;
  }
  result.statistic = 12.0 * deviation / (n * k * (k + 1.0) - ties_ / (k - 1.0));
  result.p_value = ChiSquareUpperTail(result.statistic, k - 1.0);
  const double alpha = 1.0 - confidence;
  const double df = (n - 1.0) * (k - 1.0);
  result.critical_difference =
      StudentTQuantile(1.0 - alpha / 2.0, df) *
      std::sqrt(2.0 * (n * sum_squared_ranks_ - sum_rank_sums_squared) / df);
  return result;
}

FriedmanResult FriedmanTest(const std::vector<std::vector<double>>& rows, double confidence) {
  FriedmanSums sums;
  sums.Reset(rows.empty() ? 0 : rows[0].size());
  for (const auto& row : rows) sums.AddRow(row);
  return sums.Result(confidence);
}

WilcoxonResult WilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y) {
  WilcoxonResult result;
  std::vector<double> d;
  bool zeroes = false;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    const double diff = x[i] - y[i];
    if (diff == 0.0) {
      zeroes = true;
    } else {
      d.push_back(diff);
    }
  }
  const int n = static_cast<int>(d.size());
  const double nd = static_cast<double>(n);
  std::vector<double> magnitudes(d.size());
  for (size_t i = 0; i < d.size(); ++i) magnitudes[i] = std::fabs(d[i]);
  const std::vector<double> r = AverageRanks(magnitudes);
  double v = 0.0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0) v += r[i];
  }
  result.statistic = v;
  std::vector<double> sorted_ranks = r;
  std::sort(sorted_ranks.begin(), sorted_ranks.end());
  const bool ties = std::adjacent_find(sorted_ranks.begin(), sorted_ranks.end()) !=
                    sorted_ranks.end();
  if (n < 50 && !ties && !zeroes) {
    result.exact = true;
    double p;
    if (v > nd * (nd + 1.0) / 4.0) {
      p = 1.0 - SignRankCdf(v - 1.0, n);
    } else {
      p = SignRankCdf(v, n);
    }
    result.p_value = std::min(2.0 * p, 1.0);
    std::vector<double> walsh;
    walsh.reserve(d.size() * (d.size() + 1) / 2);
    for (size_t i = 0; i < d.size(); ++i) {
      for (size_t j = i; j < d.size(); ++j) walsh.push_back((d[i] + d[j]) / 2.0);
    }
    result.estimate = Median(walsh);
  } else {
    double tie_term = 0.0;
    for (size_t i = 0; i < sorted_ranks.size();) {
      size_t j = i;
      while (j < sorted_ranks.size() && sorted_ranks[j] == sorted_ranks[i]) ++j;
      const double t = static_cast<double>(j - i);
      tie_term += t * t * t - t;
      i = j;
    }
    double z = v - nd * (nd + 1.0) / 4.0;
    const double sigma =
        std::sqrt(nd * (nd + 1.0) * (2.0 * nd + 1.0) / 24.0 - tie_term / 48.0);
    const double correction = z > 0 ? 0.5 : (z < 0 ? -0.5 : 0.0);
    z = (z - correction) / sigma;
    result.p_value = 2.0 * std::min(NormalCdf(z), 1.0 - NormalCdf(z));
    result.estimate = z;
  }
  return result;
}

double RankSumCdf(double w, int nx, int ny) {
  // counts[j][s]: subsets of j of the ranks 1..i seen so far whose rank sum is s.
  const int total = nx + ny;
  const int max_sum = nx * total;
  std::vector<std::vector<double>> counts(nx + 1, std::vector<double>(max_sum + 1, 0.0));
  counts[0][0] = 1.0;
  for (int rank = 1; rank <= total; ++rank) {
    for (int j = std::min(rank, nx); j >= 1; --j) {
      for (int s = max_sum; s >= rank; --s) counts[j][s] += counts[j - 1][s - rank];
    }
  }
  const double limit = std::floor(w + 1e-7) + nx * (nx + 1) / 2.0;
  double below = 0.0, all = 0.0;
  for (int s = 0; s <= max_sum; ++s) {
    all += counts[nx][s];
    if (s <= limit) below += counts[nx][s];
  }
  return below / all;
}

RankSumResult RankSumLess(const std::vector<double>& x, const std::vector<double>& y) {
  RankSumResult result;
  std::vector<double> both = x;
  both.insert(both.end(), y.begin(), y.end());
  const std::vector<double> r = AverageRanks(both);
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  double rank_sum = 0.0;
  for (size_t i = 0; i < x.size(); ++i) rank_sum += r[i];
  result.statistic = rank_sum - nx * (nx + 1.0) / 2.0;
  std::vector<double> sorted = both;
  std::sort(sorted.begin(), sorted.end());
  double tie_term = 0.0;  // sum of t^3 - t over groups of t tied values
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  if (x.size() < 50 && y.size() < 50 && tie_term == 0.0) {
    result.exact = true;
    result.p_value = RankSumCdf(result.statistic, static_cast<int>(x.size()), static_cast<int>(y.size()));
    return result;
  }
  const double n = nx + ny;
  const double sigma = std::sqrt(nx * ny / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0))));
  if (!(sigma > 0.0)) {  // every value tied: no evidence either way
    result.p_value = 1.0;
    return result;
  }
  result.p_value = NormalCdf((result.statistic - nx * ny / 2.0 + 0.5) / sigma);
  return result;
}

double Quantile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  // R's arithmetic (quantile.default, type 7), so that the median is R's median() to the bit:
  // (1 - h) x[lo] + h x[hi], and x[lo] itself when the two order statistics are equal.
  const double index = (static_cast<double>(x.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(index));
  const auto hi = std::min(static_cast<std::size_t>(std::ceil(index)), x.size() - 1);
  if (x[hi] == x[lo]) return x[lo];
  const double h = index - static_cast<double>(lo);
  return (1 - h) * x[lo] + h * x[hi];
}

}  // namespace shepherd
