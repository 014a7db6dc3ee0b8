#pragma once
// A branch-free double tanh that the compiler vectorizes. Eigen 3.4 has no packet tanh for
// double, so z.array().tanh() is a scalar std::tanh loop that took 70-90% of an MLP forward
// (bench/run_bench.sh). Error at most a few ulp against std::tanh (test/core/test_mlp.cpp).
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace gail_vr {

// exp(y) for |y| <= 40: y = n ln2 + r with |r| <= ln2/2, exp(r) by its Taylor series to degree 13
// (truncation below 4e-18), 2^n assembled in the exponent bits.
inline double expBounded(double y) {
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 0.6931471805598903, kLn2Lo = 5.497923018708371e-14;
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer in the low bits
  const double k = y * kLog2e + kShift;
  const double n = k - kShift;
  const double r = (y - n * kLn2Hi) - n * kLn2Lo;
  double p = 1.0 / 6227020800.0;
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  uint64_t kbits, onebits;  // unsigned: the shift drops k's high bits by design (signed, that is UB)
  const double one = 1.0;
  std::memcpy(&kbits, &k, 8);
  std::memcpy(&onebits, &one, 8);
  const uint64_t scale_bits = onebits + (kbits << 52);  // 2^n
  double scale;
  std::memcpy(&scale, &scale_bits, 8);
  return p * scale;
}

inline double fastTanh(double x) {
  const double c = x > 20.0 ? 20.0 : (x < -20.0 ? -20.0 : x);  // tanh(20) rounds to 1; NaN passes
  const double t = c * c;
  // |x| < 0.5: x + x^3 p(x^2), p a Chebyshev fit of (tanh(x)/x - 1)/x^2 on x^2 <= 0.25.
  double p = 5.946956589774769e-05;
  p = p * t + -0.00022107222975864633;
  p = p * t + 0.0005849653729022644;
  p = p * t + -0.001454959384380466;
  p = p * t + 0.0035920334653723926;
  p = p * t + -0.008863229270067843;
  p = p * t + 0.021869488297234514;
  p = p * t + -0.05396825396361009;
  p = p * t + 0.13333333333329825;
  p = p * t + -0.3333333333333333;
  const double small = c + c * t * p;
  const double e = expBounded(2.0 * c);
  const double big = (e - 1.0) / (e + 1.0);
  return std::fabs(c) < 0.5 ? small : big;
}

inline void fastTanhInPlace(double* __restrict x, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) x[i] = fastTanh(x[i]);
}

}  // namespace gail_vr
