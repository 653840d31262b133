#pragma once
// sin and cos of angles given in degrees, branch-free so that loops over arrays of angles
// vectorise: FK evaluates ~90 of these per frame and libm's sincos was a third of its time.
//
// Reduction is exact in degrees (the quadrant is a multiple of 90), then Taylor polynomials on
// [−π/4, π/4] (truncation < 5e-17); absolute error ≲ 3e-16 for |angle| < 1e6 degrees.
namespace mocapkf::motion {

inline void sincos_degrees(double degrees, double& s, double& c) {
  // Round to the nearest integer without a libm call (valid for |x| < 2^51).
  constexpr double kRound = 6755399441055744.0;  // 1.5 · 2^52
  const double q = (degrees * (1.0 / 90.0) + kRound) - kRound;
  const double r = (degrees - q * 90.0) * (3.14159265358979323846 / 180.0);
  const double r2 = r * r;
  const double sr =
      r * (1.0 + r2 * (-1.0 / 6 +
                       r2 * (1.0 / 120 +
                             r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
                                                                            r2 * (1.0 / 6227020800.0 +
                                                                                  r2 * (-1.0 / 1307674368000.0))))))));
  const double cr =
      1.0 +
      r2 * (-0.5 + r2 * (1.0 / 24 +
                         r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                                                                      r2 * (1.0 / 479001600.0 +
                                                                            r2 * (-1.0 / 87178291200.0 +
                                                                                  r2 * (1.0 / 20922789888000.0))))))));
  const double quadrant =
      q - 4.0 * ((q * 0.25 + kRound) - kRound + ((q * 0.25 - ((q * 0.25 + kRound) - kRound)) < 0 ? -1.0 : 0.0));
  // quadrant ∈ {0, 1, 2, 3}: 0 → (s, c); 1 → (c, −s); 2 → (−s, −c); 3 → (−c, s).
  const bool odd = quadrant == 1.0 || quadrant == 3.0;
  const double sin_abs = odd ? cr : sr;
  const double cos_abs = odd ? sr : cr;
  s = quadrant >= 2.0 ? -sin_abs : sin_abs;
  c = (quadrant == 1.0 || quadrant == 2.0) ? -cos_abs : cos_abs;
}

}  // namespace mocapkf::motion
