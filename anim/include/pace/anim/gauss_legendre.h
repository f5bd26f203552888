#pragma once
// Gauss–Legendre quadrature: fixed rules on [-1, 1] and an adaptive integrator built on them.
// Header-only so that the integrand inlines; used by the arc-length table (speed |x'(u)| over u).

#include <array>
#include <cmath>
#include <cstddef>

namespace pace::anim {

// N-point Gauss–Legendre rule on [-1, 1]: exact for polynomials of degree <= 2N - 1.
// Nodes are listed for the non-negative half; the rule is symmetric about 0.
template <int N>
struct GaussLegendreRule;

template <>
struct GaussLegendreRule<3> {
  static constexpr std::array<double, 2> positive_nodes{0.0, 0.774596669241483377035853079956};
  static constexpr std::array<double, 2> weights{0.888888888888888888888888888889, 0.555555555555555555555555555556};
};

template <>
struct GaussLegendreRule<5> {
  static constexpr std::array<double, 3> positive_nodes{0.0, 0.538469310105683091036314420700,
                                                        0.906179845938663992797626878299};
  static constexpr std::array<double, 3> weights{0.568888888888888888888888888889, 0.478628670499366468041291514836,
                                                 0.236926885056189087514264040720};
};

template <>
struct GaussLegendreRule<7> {
  static constexpr std::array<double, 4> positive_nodes{
      0.0, 0.405845151377397166906606412077, 0.741531185599394439863864773281, 0.949107912342758524526189684048};
  static constexpr std::array<double, 4> weights{0.417959183673469387755102040816, 0.381830050505118944950369775489,
                                                 0.279705391489276667901467771424, 0.129484966168869693270611432679};
};

// Integral of f over [a, b] by the N-point rule (N evaluations of f). Odd N only: the centre node
// is listed once, with weights[0].
template <int N, class Integrand>
double integrate_gauss_legendre(Integrand&& f, double a, double b) {
  static_assert(N % 2 == 1, "odd rules only: the centre node is stored once");
  using Rule = GaussLegendreRule<N>;
  const double centre = 0.5 * (a + b);
  const double half_width = 0.5 * (b - a);
  double sum = Rule::weights[0] * f(centre);
  for (std::size_t i = 1; i < Rule::positive_nodes.size(); ++i) {
    const double offset = half_width * Rule::positive_nodes[i];
    sum += Rule::weights[i] * (f(centre - offset) + f(centre + offset));
  }
  return half_width * sum;
}

struct QuadratureResult {
  double value = 0.0;
  double error_estimate = 0.0;  // sum over accepted pieces of |fine − coarse|
  std::size_t evaluations = 0;  // calls of the integrand
  bool converged = true;        // false if some piece hit the depth limit above tolerance
};

namespace detail {
template <int N, class Integrand>
void integrate_adaptive_piece(Integrand& f, double a, double b, double coarse, double tolerance, int depth_left,
                              QuadratureResult& result) {
  const double middle = 0.5 * (a + b);
  const double left = integrate_gauss_legendre<N>(f, a, middle);
  const double right = integrate_gauss_legendre<N>(f, middle, b);
  result.evaluations += 2 * N;
  const double fine = left + right;
  const double error = std::abs(fine - coarse);
  if (error <= tolerance || depth_left <= 0 || !(middle > a && middle < b)) {
    result.value += fine;
    result.error_estimate += error;
    if (error > tolerance) result.converged = false;
    return;
  }
  // Halving the tolerance per half keeps the summed error below the caller's tolerance.
  integrate_adaptive_piece<N>(f, a, middle, left, 0.5 * tolerance, depth_left - 1, result);
  integrate_adaptive_piece<N>(f, middle, b, right, 0.5 * tolerance, depth_left - 1, result);
}
}  // namespace detail

// Adaptive bisection: a piece is accepted when the N-point rule on it and on its two halves agree to
// within its share of absolute_tolerance; the finer value is kept.
template <int N = 5, class Integrand>
QuadratureResult integrate_adaptive(Integrand&& f, double a, double b, double absolute_tolerance, int max_depth = 40) {
  QuadratureResult result;
  if (!(b > a)) return result;
  const double coarse = integrate_gauss_legendre<N>(f, a, b);
  result.evaluations = N;
  detail::integrate_adaptive_piece<N>(f, a, b, coarse, absolute_tolerance, max_depth, result);
  return result;
}

}  // namespace pace::anim
