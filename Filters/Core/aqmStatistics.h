// Small statistics helpers shared by the packing figures and the mesh quality.
#ifndef aqmStatistics_h
#define aqmStatistics_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace aqm
{
/// The q-quantile (0 <= q <= 1) of v, nearest rank; 0 for an empty v.
inline double Percentile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  const size_t k =
    std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}

#endif
