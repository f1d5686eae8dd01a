#pragma once
// Statistics for the tests of random draws (the streams and the informed sampler).
#include <cmath>

namespace ritstar::test_support {

// Critical value of the chi-square distribution with k degrees of freedom at upper-tail
// probability 0.001 (z = 3.0902), by the Wilson-Hilferty approximation (accurate to a few per
// cent for k >= 5, which is far below the margin by which a wrong sampler fails).
inline double chi_square_critical_p001(int k) {
  const double z = 3.0902;
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

}  // namespace ritstar::test_support
