// Evaluates one Hermite path segment through the installed pace::anim and prints its position and
// derivative at u = 0.5; install_consumer_test.sh compares them with the hand-computed values.
#include <iostream>

#include "pace/anim/path.h"

int main() {
  // p0 = (0, 0, 0) with tangent m0 = (4, 0, 0), p1 = (4, 2, 8) with m1 = (0, 4, 0), u = 0 and 1.
  const auto path = pace::anim::Path::hermite({{0, 0, 0}, {4, 2, 8}}, {{4, 0, 0}, {0, 4, 0}});
  const pace::anim::PathSample sample = path.evaluate(0.5);
  std::cout << "position " << sample.position.x << ' ' << sample.position.y << ' ' << sample.position.z
            << " derivative " << sample.derivative.x << ' ' << sample.derivative.y << ' ' << sample.derivative.z
            << '\n';
}
