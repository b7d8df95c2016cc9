// Hip, knee, ankle and sole: the chain closes (sole at z = 0), the offsets are the documented ones
// (gait2392 / Christophy hip, Winter 2009 fractions) and the reference subject stands (whole-body
// COM between heel and ball contacts). Hand values are worked out in the comments.
#include <catch2/catch.hpp>

#include <cmath>

#include "anthropometry/rigid_math.h"
#include "test/anthropometry/test_support.h"

using namespace spine::anthro;

namespace {
constexpr double kTol = 1e-9;
const double kH = 1.78;
const double kS = 1.78 / 1.80;  // gait2392 scaled to the subject
}  // namespace

TEST_CASE("hip centres: gait2392 offset from the L5/S1 joint", "[anthropometry][legs]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  // L5/S1 disc origin (-0.00308, 0, 0.99); OpenSim hip - L5S1 = (0.0273, -0.0881, 0.0835) -> ours
  // (0.0273, -0.0835, -0.0881) * 1.78/1.80 -> hip_r = (0.0239166667, -0.0825722222, 0.9028788889).
  const Hinge& hipR = a.hinge("hip_r");
  CHECK(hipR.parent == "pelvis");
  CHECK(hipR.child == "thigh_r");
  CHECK(hipR.centre_G[0] == Approx(0.0239166667).margin(1e-9));
  CHECK(hipR.centre_G[1] == Approx(-0.0825722222).margin(1e-9));
  CHECK(hipR.centre_G[2] == Approx(0.9028788889).margin(1e-9));
  const Hinge& hipL = a.hinge("hip_l");
  CHECK(hipL.centre_G[0] == hipR.centre_G[0]);
  CHECK(hipL.centre_G[1] == -hipR.centre_G[1]);
  CHECK(hipL.centre_G[2] == hipR.centre_G[2]);
}

TEST_CASE("the hip-knee-ankle-sole chain closes", "[anthropometry][legs]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  for (const std::string side : {"_r", "_l"}) {
    INFO("side " << side);
    const Vec3 hip = a.hinge("hip" + side).centre_G, knee = a.hinge("knee" + side).centre_G,
               ankle = a.hinge("ankle" + side).centre_G;
    // Sole: the ankle is 0.039 H above z = 0 (Winter 2009), feet under the hips.
    CHECK(ankle[2] == Approx(0.039 * kH).margin(kTol));
    CHECK(ankle[1] == hip[1]);
    CHECK(knee[1] == hip[1]);
    // Straight leg: the knee on the hip-ankle line, splitting it 0.245 : 0.246.
    const Vec3 expectedKnee = math::lerp(hip, ankle, 0.245 / (0.245 + 0.246));
    for (int i = 0; i < 3; ++i) CHECK(knee[i] == Approx(expectedKnee[i]).margin(kTol));
    const Segment& thigh = a.segment("thigh" + side);
    const Segment& shank = a.segment("shank" + side);
    const Segment& foot = a.segment("foot" + side);
    CHECK(thigh.length + shank.length == Approx(math::norm(math::sub(hip, ankle))).margin(kTol));
    // Segment frames sit at their proximal joints; hinges name parent and child.
    for (int i = 0; i < 3; ++i) {
      CHECK(thigh.origin_G[i] == hip[i]);
      CHECK(shank.origin_G[i] == knee[i]);
      CHECK(foot.origin_G[i] == ankle[i]);
    }
    CHECK(a.hinge("knee" + side).parent == "thigh" + side);
    CHECK(a.hinge("knee" + side).child == "shank" + side);
    CHECK(a.hinge("ankle" + side).parent == "shank" + side);
    CHECK(a.hinge("ankle" + side).child == "foot" + side);
    // de Leva male: thigh COM 40.95 % from the hip, shank COM 43.95 % from the knee.
    const Vec3 thighCom = math::add(thigh.origin_G, thigh.com_B), shankCom = math::add(shank.origin_G, shank.com_B);
    const Vec3 expThigh = math::lerp(hip, knee, 0.4095), expShank = math::lerp(knee, ankle, 0.4395);
    for (int i = 0; i < 3; ++i) {
      CHECK(thighCom[i] == Approx(expThigh[i]).margin(kTol));
      CHECK(shankCom[i] == Approx(expShank[i]).margin(kTol));
    }
  }
  // The correction that makes Winter's lengths fit, and its size (docs/anthropometry.md §5.2).
  const double legLength = math::norm(math::sub(a.hinge("hip_r").centre_G, a.hinge("ankle_r").centre_G));
  CHECK(a.leg_length_correction == Approx(legLength / (0.491 * kH)).epsilon(1e-12));
  CHECK(a.leg_length_correction > 0.94);
  CHECK(a.leg_length_correction < 0.97);
}

TEST_CASE("foot contact points", "[anthropometry][legs]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  REQUIRE(a.contacts.size() == 10);   // heel, two ball points, ball on the midline, toe; per foot
  const double halfWidth = 0.055 * kH / 2;
  for (const std::string side : {"_r", "_l"}) {
    INFO("side " << side);
    const Vec3 ankle = a.hinge("ankle" + side).centre_G;
    const ContactPoint& heel = a.contact("heel" + side);
    const ContactPoint& med = a.contact("ball_medial" + side);
    const ContactPoint& lat = a.contact("ball_lateral" + side);
    for (const ContactPoint* c : {&heel, &med, &lat}) {
      CHECK(c->body == "foot" + side);
      CHECK(c->point_G[2] == 0.0);
    }
    CHECK(heel.point_G[0] == Approx(ankle[0] - 0.04877 * kS).margin(kTol));
    CHECK(heel.point_G[1] == ankle[1]);
    CHECK(med.point_G[0] == Approx(ankle[0] + 0.13003 * kS).margin(kTol));
    CHECK(lat.point_G[0] == med.point_G[0]);
    // Medial is nearer the midline.
    CHECK(std::abs(med.point_G[1]) == Approx(std::abs(ankle[1]) - halfWidth).margin(kTol));
    CHECK(std::abs(lat.point_G[1]) == Approx(std::abs(ankle[1]) + halfWidth).margin(kTol));
    // Heel-ball-toe layout: ball on the midline at the metatarsal heads, toe tip one foot length
    // (Winter 2009: 0.152 H) ahead of the heel.
    const ContactPoint& ball = a.contact("ball" + side);
    const ContactPoint& toe = a.contact("toe" + side);
    CHECK(ball.point_G[0] == med.point_G[0]);
    CHECK(ball.point_G[1] == ankle[1]);
    CHECK(toe.point_G[0] - heel.point_G[0] == Approx(0.152 * kH).margin(kTol));
    CHECK(toe.point_G[1] == ankle[1]);
    CHECK(toe.point_G[2] == 0.0);
  }
  CHECK(a.contact("heel_r").point_G[1] < 0);  // right foot on -y (y points left)
}

TEST_CASE("the reference subject stands: COM between heel and balls", "[anthropometry][legs][stance]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  // Whole-body COM from the segments, computed here independently of wholeBodyCom_G().
  double m = 0, mx = 0, mz = 0;
  for (const Segment& s : a.segments) {
    const Vec3 c = math::add(s.origin_G, math::toGlobal(s.pitch, s.com_B));
    m += s.mass;
    mx += s.mass * c[0];
    mz += s.mass * c[2];
  }
  const Vec3 com = a.wholeBodyCom_G();
  CHECK(com[0] == Approx(mx / m).margin(1e-12));
  CHECK(com[2] == Approx(mz / m).margin(1e-12));
  CHECK(com[1] == Approx(0.0).margin(1e-12));
  CHECK(com[0] > a.contact("heel_r").point_G[0]);
  CHECK(com[0] < a.contact("ball_medial_r").point_G[0]);
  // Design target: 5 cm in front of the ankle (docs/anthropometry.md §5.3).
  CHECK(com[0] - a.hinge("ankle_r").centre_G[0] == Approx(0.05).margin(1e-9));
  // A human COM height: 0.53..0.58 H.
  CHECK(com[2] / kH > 0.53);
  CHECK(com[2] / kH < 0.58);
}

TEST_CASE("leg inertias follow the segment axis", "[anthropometry][legs]") {
  const Anthropometry a = computeAnthropometry(anthro_test::referenceSubject(), anthro_test::dataDir());
  const Segment& thigh = a.segment("thigh_r");
  // Trace is invariant under rotation: m L^2 (r_sag^2 + r_trans^2 + r_long^2), de Leva male thigh.
  const double L = thigh.length;
  const double trace = thigh.mass * L * L * (0.329 * 0.329 + 0.329 * 0.329 + 0.149 * 0.149);
  CHECK(thigh.inertia_B[0] + thigh.inertia_B[1] + thigh.inertia_B[2] == Approx(trace).epsilon(1e-12));
  CHECK(thigh.inertia_B[1] == Approx(thigh.mass * std::pow(0.329 * L, 2)).epsilon(1e-12));
}
