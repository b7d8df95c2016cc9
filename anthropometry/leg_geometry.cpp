#include "anthropometry/leg_geometry.h"

#include <cmath>
#include <stdexcept>

#include "anthropometry/rigid_math.h"

namespace spine::anthro {

namespace {

const DeLevaRow& row(const std::map<std::string, DeLevaRow>& t, const std::string& segment) {
  const auto it = t.find(segment);
  if (it == t.end()) throw std::runtime_error("deleva1996_segments.csv: no row '" + segment + "'");
  return it->second;
}

// Inertia of a straight leg segment from `top` to `bottom`, principal about its own axes (z along
// the segment), expressed in axes parallel to G.
std::array<double, 6> segmentInertia(double mass, const DeLevaRow& r, double length, const Vec3& top,
                                     const Vec3& bottom) {
  const Vec3 up = math::scale(math::sub(top, bottom), 1.0 / length);
  const double tilt = std::atan2(up[0], up[2]);  // R_y(tilt) z = up
  const math::Inertia6 I_S =
      math::fromRadiiOfGyration(mass, r.r_sag * length, r.r_trans * length, r.r_long * length);
  return math::rotateAboutY(I_S, tilt);
}

Segment makeSegment(const std::string& name, double mass, const Vec3& origin, const Vec3& com_G,
                    const std::array<double, 6>& inertia, double length, double wobbling) {
  Segment s;
  s.name = name;
  s.mass = mass;
  s.origin_G = origin;
  s.pitch = 0;
  s.com_B = math::sub(com_G, origin);
  s.inertia_B = inertia;
  s.length = length;
  s.wobbling_fraction = wobbling;
  return s;
}

}  // namespace

LegMasses splitLegMass(double legMass, const std::map<std::string, DeLevaRow>& deLeva) {
  const double ft = row(deLeva, "thigh").mass_fraction, fs = row(deLeva, "shank").mass_fraction,
               ff = row(deLeva, "foot").mass_fraction;
  LegMasses m;
  m.thigh = legMass * ft / (ft + fs + ff);
  m.shank = legMass * fs / (ft + fs + ff);
  m.foot = legMass - m.thigh - m.shank;
  return m;
}

Legs buildLegs(const LegInputs& in, double ankleX) {
  const BodyParameters& p = *in.params;
  const double H = in.subject.height;
  const double sOpenSim = H / p.get("opensim_model_height", "m");
  const double thighF = p.get("thigh_length_per_height", "1"), shankF = p.get("shank_length_per_height", "1");
  const double ankleHeight = p.get("ankle_height_per_height", "1") * H;
  const double footLength = p.get("foot_length_per_height", "1") * H;
  const double footWidth = p.get("foot_width_per_height", "1") * H;
  const double heelDx = p.get("heel_x_from_ankle", "m") * sOpenSim;
  const double ballDx = p.get("ball_x_from_ankle", "m") * sOpenSim;
  const double footComHeight = p.get("foot_com_height_per_ankle_height", "1") * ankleHeight;
  const DeLevaRow& thigh = row(*in.deLeva, "thigh");
  const DeLevaRow& shank = row(*in.deLeva, "shank");
  const DeLevaRow& foot = row(*in.deLeva, "foot");

  Legs legs;
  for (int side = 0; side < 2; ++side) {
    const std::string sfx = side == 0 ? "_r" : "_l";
    const Vec3& hip = in.hips[side];
    const Vec3 ankle = {ankleX, hip[1], ankleHeight};
    const double legLength = math::norm(math::sub(hip, ankle));
    if (!(hip[2] > ankleHeight))
      throw std::runtime_error("anthropometry: the hip centre lies below the ankle height");
    legs.length_correction = legLength / ((thighF + shankF) * H);
    const Vec3 knee = math::lerp(hip, ankle, thighF / (thighF + shankF));
    const double thighLength = math::norm(math::sub(knee, hip));
    const double shankLength = legLength - thighLength;

    legs.segments.push_back(makeSegment("thigh" + sfx, in.masses.thigh, hip,
                                        math::lerp(hip, knee, thigh.com_fraction),
                                        segmentInertia(in.masses.thigh, thigh, thighLength, hip, knee), thighLength,
                                        p.get("wobbling_fraction_thigh", "1")));
    legs.segments.push_back(makeSegment("shank" + sfx, in.masses.shank, knee,
                                        math::lerp(knee, ankle, shank.com_fraction),
                                        segmentInertia(in.masses.shank, shank, shankLength, knee, ankle), shankLength,
                                        p.get("wobbling_fraction_shank", "1")));
    // Foot: de Leva's COM on the heel-toe line, raised to a fraction of the ankle height.
    const double heelX = ankleX + heelDx;
    const Vec3 footCom = {heelX + foot.com_fraction * footLength, hip[1], footComHeight};
    const auto footInertia = math::fromRadiiOfGyration(in.masses.foot, foot.r_long * footLength,
                                                       foot.r_trans * footLength, foot.r_sag * footLength);
    legs.segments.push_back(makeSegment("foot" + sfx, in.masses.foot, ankle, footCom, footInertia, footLength,
                                        p.get("wobbling_fraction_foot", "1")));

    legs.hinges.push_back({"hip" + sfx, "pelvis", "thigh" + sfx, hip});
    legs.hinges.push_back({"knee" + sfx, "thigh" + sfx, "shank" + sfx, knee});
    legs.hinges.push_back({"ankle" + sfx, "shank" + sfx, "foot" + sfx, ankle});

    // Medial is towards the midline: +y for the right foot (y < 0), -y for the left one.
    const double medial = hip[1] < 0 ? +1.0 : -1.0;
    const std::string footName = "foot" + sfx;
    legs.contacts.push_back({"heel" + sfx, footName, {heelX, hip[1], 0}});
    legs.contacts.push_back({"ball_medial" + sfx, footName, {ankleX + ballDx, hip[1] + medial * footWidth / 2, 0}});
    legs.contacts.push_back({"ball_lateral" + sfx, footName, {ankleX + ballDx, hip[1] - medial * footWidth / 2, 0}});
    // The sagittal heel-ball-toe layout (Günther & Ruder 2003 use heel, ball and toe points): the
    // ball on the foot's midline at the metatarsal heads, the toe tip one foot length (Winter 2009)
    // ahead of the heel. A scenario picks three of these five points per foot (<contact layout>).
    legs.contacts.push_back({"ball" + sfx, footName, {ankleX + ballDx, hip[1], 0}});
    legs.contacts.push_back({"toe" + sfx, footName, {heelX + footLength, hip[1], 0}});
  }
  return legs;
}

}  // namespace spine::anthro
