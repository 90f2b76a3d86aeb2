#include "shepherd/common/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace shepherd {
namespace {

constexpr double kEpsilon = 1e-16;
constexpr double kTiny = 1e-300;
constexpr int kMaxIterations = 10000;

// Series for P(a, x), good when x < a + 1.
double GammaPSeries(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * kEpsilon) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) (modified Lentz), good when x >= a + 1.
double GammaQContinuedFraction(double a, double x) {
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// Continued fraction of the incomplete beta function (modified Lentz).
double BetaContinuedFraction(double x, double a, double b) {
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m < kMaxIterations; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return h;
}

// Upper tail P(T > t) for t >= 0.
double StudentTUpperTail(double t, double df) {
  const double x = df / (df + t * t);
  return 0.5 * RegularizedBeta(x, 0.5 * df, 0.5);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double RegularizedGammaP(double a, double x) {
  if (x <= 0.0) return 0.0;
  if (x < a + 1.0) return GammaPSeries(a, x);
  return 1.0 - GammaQContinuedFraction(a, x);
}

double RegularizedGammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  if (x < a + 1.0) return 1.0 - GammaPSeries(a, x);
  return GammaQContinuedFraction(a, x);
}

double RegularizedBeta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use the symmetry
  // I_x(a, b) = 1 - I_{1-x}(b, a) otherwise.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(x, a, b) / a;
  return 1.0 - front * BetaContinuedFraction(1.0 - x, b, a) / b;
}

double ChiSquareUpperTail(double x, double df) {
  if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  return RegularizedGammaQ(0.5 * df, 0.5 * x);
}

double StudentTCdf(double t, double df) {
  if (t >= 0.0) return 1.0 - StudentTUpperTail(t, df);
  return StudentTUpperTail(-t, df);
}

double StudentTQuantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -StudentTQuantile(1.0 - p, df);
  // Solve P(T > t) = 1 - p for t > 0 by bracketing and bisection on the upper tail, which is
  // accurate in the far tail where 1 - CDF would cancel.
  const double tail = 1.0 - p;
  double lo = 0.0, hi = 1.0;
  while (StudentTUpperTail(hi, df) > tail) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 2000 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (StudentTUpperTail(mid, df) > tail) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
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

FriedmanResult FriedmanTest(const std::vector<std::vector<double>>& rows, double confidence) {
  FriedmanResult result;
  const double n = static_cast<double>(rows.size());
  const size_t k_columns = rows.empty() ? 0 : rows[0].size();
  const double k = static_cast<double>(k_columns);
  result.rank_sums.assign(k_columns, 0.0);
  double sum_squared_ranks = 0.0;  // A
  double ties = 0.0;               // sum over rows and tie groups of (t^3 - t)
  for (const auto& row : rows) {
    const std::vector<double> r = AverageRanks(row);
    for (size_t c = 0; c < k_columns; ++c) {
      result.rank_sums[c] += r[c];
      sum_squared_ranks += r[c] * r[c];
    }
    std::vector<double> sorted = r;
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size();) {
      size_t j = i;
      while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
      const double t = static_cast<double>(j - i);
      ties += t * t * t - t;
      i = j;
    }
  }
  double deviation = 0.0, sum_rank_sums_squared = 0.0;
  for (double rs : result.rank_sums) {
    deviation += (rs - n * (k + 1.0) / 2.0) * (rs - n * (k + 1.0) / 2.0);
    sum_rank_sums_squared += rs * rs;
  }
  result.statistic = 12.0 * deviation / (n * k * (k + 1.0) - ties / (k - 1.0));
  result.p_value = ChiSquareUpperTail(result.statistic, k - 1.0);
  const double alpha = 1.0 - confidence;
  const double df = (n - 1.0) * (k - 1.0);
  result.critical_difference =
      StudentTQuantile(1.0 - alpha / 2.0, df) *
      std::sqrt(2.0 * (n * sum_squared_ranks - sum_rank_sums_squared) / df);
  return result;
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

double Quantile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  const double h = (static_cast<double>(x.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

}  // namespace shepherd
