// Small statistics helpers shared by the packing figures and the mesh quality.
#ifndef aqmStatistics_h
#define aqmStatistics_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace aqm
{
/// The index, in ascending order, of the q-quantile (0 <= q <= 1) of n > 0 values, nearest rank.
inline size_t NearestRank(size_t n, double q)
{
  return std::min(n - 1, static_cast<size_t>(std::floor(q * static_cast<double>(n - 1) + 0.5)));
}

/// The q-quantile (0 <= q <= 1) of v, nearest rank; 0 for an empty v.
inline double Percentile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  const size_t k = NearestRank(v.size(), q);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}

#endif
