// The one look-at basis (pace/world/look_at.h) against frames derived by hand, and its refusals.
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include "pace/world/look_at.h"

using pace::world::look_at_basis;
using pace::world::look_at_rotation;
using pace::world::LookAtBasis;

namespace {

void check_equal(glm::dvec3 actual, glm::dvec3 expected) {
  for (int i = 0; i < 3; ++i) CHECK(actual[i] == Approx(expected[i]).margin(1e-15));
}

}  // namespace

TEST_CASE("look_at_basis: down -Z with +Y up is the identity frame, whatever up's length") {
  const LookAtBasis basis = look_at_basis({0, 0, 5}, {0, 0, 0}, {0, 2, 0});
  REQUIRE(basis.failure == LookAtBasis::Failure::none);
  check_equal(basis.forward, {0, 0, -1});
  check_equal(basis.right, {1, 0, 0});
  check_equal(basis.up, {0, 1, 0});
}

TEST_CASE("look_at_basis: an up not orthogonal to the view is made so") {
  // forward +X; f × (1, 1, 0)/√2 = (0, 0, 1)/√2, so right +Z; up = right × forward = +Y.
  const LookAtBasis basis = look_at_basis({1, 1, 1}, {4, 1, 1}, {1, 1, 0});
  REQUIRE(basis.failure == LookAtBasis::Failure::none);
  check_equal(basis.forward, {1, 0, 0});
  check_equal(basis.right, {0, 0, 1});
  check_equal(basis.up, {0, 1, 0});
}

TEST_CASE("look_at_rotation: columns right, up and -forward, a proper rotation") {
  const LookAtBasis basis = look_at_basis({2, -1, 3}, {-1, 4, 0.5}, {0.3, 1, -0.2});
  REQUIRE(basis.failure == LookAtBasis::Failure::none);
  const glm::dmat3 rotation = look_at_rotation(basis);
  // The camera looks down its local -Z with +Y up and +X right.
  check_equal(rotation * glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(-3, 5, -2.5)));
  check_equal(rotation * glm::dvec3(1, 0, 0), basis.right);
  CHECK(glm::dot(basis.right, basis.up) == Approx(0).margin(1e-15));
  CHECK(glm::dot(basis.right, basis.forward) == Approx(0).margin(1e-15));
  CHECK(glm::dot(basis.up, basis.forward) == Approx(0).margin(1e-15));
  CHECK(glm::length(basis.right) == Approx(1));
  CHECK(glm::length(basis.up) == Approx(1));
  CHECK(glm::determinant(rotation) == Approx(1));
  // The image's up leans towards the given one.
  CHECK(glm::dot(basis.up, glm::dvec3(0.3, 1, -0.2)) > 0);
}

TEST_CASE("look_at_basis: no frame for a view of no direction or an up along it") {
  CHECK(look_at_basis({1, 2, 3}, {1, 2, 3}, {0, 1, 0}).failure == LookAtBasis::Failure::look_at_is_position);
  CHECK(look_at_basis({0, 0, 5}, {0, 0, 0}, {0, 0, 0}).failure == LookAtBasis::Failure::up_is_zero);
  CHECK(look_at_basis({0, 0, 5}, {0, 0, 0}, {0, 0, -3}).failure == LookAtBasis::Failure::up_along_view);
  // sin(angle) = 1e-12 is below min_up_sine (1e-9); 1e-6 is above it.
  CHECK(look_at_basis({0, 0, 5}, {0, 0, 0}, {1e-12, 0, 1}).failure == LookAtBasis::Failure::up_along_view);
  CHECK(look_at_basis({0, 0, 5}, {0, 0, 0}, {1e-6, 0, 1}).failure == LookAtBasis::Failure::none);
}
