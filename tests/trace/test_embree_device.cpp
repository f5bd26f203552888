#include <stdexcept>

#include <catch2/catch.hpp>

#include "embree_device.h"

using pace::trace::EmbreeDevice;

TEST_CASE("an Embree error becomes a runtime_error carrying Embree's message", "[embree]") {
  const EmbreeDevice device;
  CHECK_THROWS_AS(device.new_geometry(static_cast<RTCGeometryType>(999)), std::runtime_error);
  CHECK_NOTHROW(device.check("nothing pending"));  // the error was consumed by the throw
  try {
    (void)device.new_geometry(static_cast<RTCGeometryType>(999));
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(),
               Catch::StartsWith("creating an Embree geometry: Embree: ") && Catch::Contains("invalid geometry type"));
  }
}

TEST_CASE("Embree handles release on destruction and move ownership", "[embree]") {
  const EmbreeDevice device;
  pace::trace::EmbreeScene scene = device.new_scene();
  REQUIRE(scene);
  pace::trace::EmbreeScene moved = std::move(scene);
  CHECK_FALSE(scene);  // NOLINT(bugprone-use-after-move): the moved-from handle is empty by contract
  CHECK(moved);
  moved.reset();
  CHECK_FALSE(moved);
  CHECK_NOTHROW(device.check("releasing"));
}
