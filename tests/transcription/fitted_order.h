#pragma once
// Test helper: the least-squares slope of log(error) against log(h), h = 1 / intervals.
#include <cmath>
#include <vector>

namespace sotp::testing_support {

inline double FittedOrder(const std::vector<int>& intervals, const std::vector<double>& errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(intervals.size());
  for (size_t i = 0; i < intervals.size(); ++i) {
    const double x = std::log(1.0 / intervals[i]), y = std::log(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace sotp::testing_support
