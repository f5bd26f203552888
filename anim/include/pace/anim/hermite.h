#pragma once
// The cubic Hermite basis as small pure functions, returning value and derivatives together.

namespace pace::anim {

// A cubic and its first and second derivatives at one parameter value.
struct HermiteSample {
  double value;
  double first;   // d value / d parameter
  double second;  // d^2 value / d parameter^2
};

// The cubic p(s) on s in [0, 1] with p(0) = p0, p(1) = p1, p'(0) = m0, p'(1) = m1, where the slopes
// m0 and m1 are per unit s. Written in power form p0 + s (m0 + s (c2 + s c3)), which is the Hermite
// basis h00 p0 + h10 m0 + h01 p1 + h11 m1 expanded.
constexpr HermiteSample hermite_unit(double s, double p0, double m0, double p1, double m1) noexcept {
  const double c2 = 3.0 * (p1 - p0) - 2.0 * m0 - m1;
  const double c3 = 2.0 * (p0 - p1) + m0 + m1;
  return {p0 + s * (m0 + s * (c2 + s * c3)),   //
          m0 + s * (2.0 * c2 + s * 3.0 * c3),  //
          2.0 * c2 + 6.0 * s * c3};
}

// The four Hermite basis functions at s in [0, 1] and their derivatives d/ds, for values that are not
// scalars (a quaternion's components): p(s) = h00 p0 + h10 m0 + h01 p1 + h11 m1.
struct HermiteBasis {
  double h00, h10, h01, h11;  // weights of p0, m0, p1, m1
  double d00, d10, d01, d11;  // their derivatives d/ds
};

constexpr HermiteBasis hermite_basis(double s) noexcept {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s,    3 * s2 - 2 * s3, s3 - s2,
          6 * s2 - 6 * s,      3 * s2 - 4 * s + 1, 6 * s - 6 * s2,  3 * s2 - 2 * s};
}

// The same cubic on t in [t0, t1], with slopes m0, m1 per unit t; derivatives are with respect to t.
// Requires t1 > t0.
constexpr HermiteSample hermite(double t, double t0, double t1, double p0, double m0, double p1, double m1) noexcept {
  const double h = t1 - t0;
  const double inverse_h = 1.0 / h;  // one division instead of three
  const double s = (t - t0) * inverse_h;
  const HermiteSample unit = hermite_unit(s, p0, m0 * h, p1, m1 * h);
  return {unit.value, unit.first * inverse_h, unit.second * (inverse_h * inverse_h)};
}

}  // namespace pace::anim
