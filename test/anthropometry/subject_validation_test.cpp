// Bad subjects and bad names.
#include <catch2/catch.hpp>

#include <limits>

#include "test/anthropometry/test_support.h"

using namespace spine::anthro;
using Catch::Matchers::Contains;

TEST_CASE("non-physical or absurd subjects throw std::invalid_argument", "[anthropometry][validation]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string dir = anthro_test::dataDir();
  CHECK_THROWS_AS(computeAnthropometry({0.0, 1.78, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({-68.0, 1.78, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({19.9, 1.78, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({250.1, 1.78, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({nan, 1.78, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({68.0, 0.0, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({68.0, 0.99, Sex::Female}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({68.0, 2.31, Sex::Female}, dir), std::invalid_argument);
  CHECK_THROWS_AS(computeAnthropometry({68.0, inf, Sex::Male}, dir), std::invalid_argument);
  CHECK_THROWS_WITH(computeAnthropometry({300.0, 1.78, Sex::Male}, dir), Contains("mass") && Contains("300"));
  CHECK_THROWS_WITH(computeAnthropometry({68.0, 17.8, Sex::Male}, dir), Contains("height") && Contains("17.8"));
  // The limits themselves are allowed.
  CHECK_NOTHROW(computeAnthropometry({20.0, 1.0, Sex::Female}, dir));
  CHECK_NOTHROW(computeAnthropometry({250.0, 2.3, Sex::Male}, dir));
}

TEST_CASE("accessors throw std::out_of_range naming the missing item", "[anthropometry][validation]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  CHECK_THROWS_AS(a.segment("L6"), std::out_of_range);
  CHECK_THROWS_WITH(a.segment("L6"), Contains("L6"));
  CHECK_THROWS_WITH(a.vertebra("C3"), Contains("C3"));
  CHECK_THROWS_WITH(a.disc("L5L6"), Contains("L5L6"));
  CHECK_THROWS_WITH(a.hinge("elbow_r"), Contains("elbow_r"));
  CHECK_THROWS_WITH(a.contact("hallux_r"), Contains("hallux_r"));
  CHECK_NOTHROW(a.segment("foot_l"));
  CHECK_NOTHROW(a.vertebra("C7"));
}

TEST_CASE("segment, hinge and contact names", "[anthropometry][validation]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  const char* segments[] = {"pelvis", "L5", "L4", "L3", "L2", "L1", "upper_body",
                            "thigh_r", "shank_r", "foot_r", "thigh_l", "shank_l", "foot_l"};
  REQUIRE(a.segments.size() == 13);
  for (int i = 0; i < 13; ++i) CHECK(a.segments[i].name == segments[i]);
  REQUIRE(a.hinges.size() == 6);
  for (const char* h : {"hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l"}) CHECK_NOTHROW(a.hinge(h));
}
