#include "sim/mujoco/segment_parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/anthropometric_tables.hpp"
#include "core/units.hpp"

namespace stance::sim::mujoco {

namespace {

// de Leva 1996 Table 4 and Winter 2009 Fig. 4.1's landmarks: core/anthropometric_tables.hpp
// (shared with control/'s body model).
using namespace anthropometry;  // DeLevaSegment, its rows (kHead, kThigh, ...), the landmarks

constexpr double kMinHeightM = 1.40, kMaxHeightM = 2.10;
constexpr double kMinBmi = 15.0, kMaxBmi = 40.0;

struct Scaled {
  double length, mass;
  const DeLevaSegment& table;
  double com_from_first() const { return table.com_pct / 100.0 * length; }
  // Principal moments for a segment whose long axis is vertical: x (AP) about the transverse
  // axis, y (ML) about the sagittal one, z along it.
  Vec3 upright_inertia() const {
    const auto i = [&](double pct) { return mass * std::pow(pct / 100.0 * length, 2); };
    return {i(table.r_transverse_pct), i(table.r_sagittal_pct), i(table.r_longitudinal_pct)};
  }
};

Scaled scaled(const DeLevaSegment& t, double mass_kg, double height_m) {
  return {t.length_mm / kDeLevaStatureMm * height_m, t.mass_pct / 100.0 * mass_kg, t};
}

// Adds a part at `com` (with principal moments along the design axes) to a composite.
struct Composite {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  struct Part {
    double mass;
    Eigen::Vector3d com;
    Vec3 inertia;
  };
  std::vector<Part> parts;
  void add(double m, Vec3 com, Vec3 inertia) {
    const Eigen::Vector3d c(com.x, com.y, com.z);
    mass += m;
    first_moment += m * c;
    parts.push_back({m, c, inertia});
  }
  SegmentInertia about_own_com() const {
    SegmentInertia s;
    s.mass_kg = mass;
    const Eigen::Vector3d com = first_moment / mass;
    s.com_m = {com.x(), com.y(), com.z()};
    for (const Part& p : parts) {
      const Eigen::Vector3d d = p.com - com;
      // Parallel axes; every part's principal axes are the design axes and the composite is
      // symmetric about the sagittal plane with no fore-aft offsets, so no products arise.
      s.inertia_kgm2.x += p.inertia.x + p.mass * (d.y() * d.y() + d.z() * d.z());
      s.inertia_kgm2.y += p.inertia.y + p.mass * (d.x() * d.x() + d.z() * d.z());
      s.inertia_kgm2.z += p.inertia.z + p.mass * (d.x() * d.x() + d.y() * d.y());
    }
    return s;
  }
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

double SegmentParameters::total_mass_kg() const {
  return 2.0 * (foot.mass_kg + shank.mass_kg + thigh.mass_kg) + pelvis.mass_kg + hat.mass_kg;
}

double SegmentParameters::weight_n() const { return mass_kg * kGravity; }

SegmentParameters segment_parameters_from(double mass_kg, double height_m) {
  if (!(height_m >= kMinHeightM && height_m <= kMaxHeightM)) {
    throw std::invalid_argument(
        "subject.height_m: " + number(height_m) + " m is outside 1.4-2.1 m, the range the 3-D " +
        "model's segment scaling (de Leva 1996, young adults of 1.60-1.90 m) is used for");
  }
  const double bmi = mass_kg / (height_m * height_m);
  if (!(bmi >= kMinBmi && bmi <= kMaxBmi)) {
    throw std::invalid_argument(
        "subject.mass_kg: " + number(mass_kg) + " kg at " + number(height_m) +
        " m is a body mass index of " + number(std::round(bmi * 10.0) / 10.0) +
        " kg/m^2, outside 15-40: the 3-D model's fixed segment mass fractions (de Leva 1996) "
        "would misplace the mass");
  }
  const double M = mass_kg, H = height_m;
  SegmentParameters p;
  p.mass_kg = M;
  p.height_m = H;
  const Scaled head = scaled(kHead, M, H), upt = scaled(kUpperTrunk, M, H),
               mpt = scaled(kMiddleTrunk, M, H), lpt = scaled(kLowerTrunk, M, H),
               upper_arm = scaled(kUpperArm, M, H), forearm = scaled(kForearm, M, H),
               hand = scaled(kHand, M, H), thigh = scaled(kThigh, M, H),
               shank = scaled(kShank, M, H), foot = scaled(kFoot, M, H);

  // Winter 2009 Fig. 4.1 as rung 1: ankle 0.039 H, shoulder 0.818 H, foot width 0.055 H,
  // the ankle ~1/4 of the foot's length ahead of the heel (sim/anthropometry.cpp).
  p.ankle_z = kAnkleHeightPerStature * H;
  p.knee_z = p.ankle_z + shank.length;
  p.hip_z = p.knee_z + thigh.length;
  p.lumbar_z = p.hip_z + lpt.length;  // the lumbosacral joint at de Leva's OMPH landmark
  p.shoulder_z = kShoulderHeightPerStature * H;
  // Bell, Pedersen & Brand 1990 as rung 1 (sim/anthropometry.cpp).
  p.hip_joint_separation = kHipSeparationPerStature * H;
  // Biacromial breadth 0.259 H (Winter Fig. 4.1) less ~4 cm on each side from the acromion to
  // the glenohumeral joint centre (assumed).
  p.shoulder_separation = kBiacromialPerStature * H - kAcromionsToShoulderJointsM;
  p.foot_length = foot.length;
  p.foot_width = kFootWidthPerStature * H;
  p.heel_behind_ankle = kHeelBehindAnklePerFootLength * foot.length;

  p.foot.mass_kg = foot.mass;
  p.foot.com_m = {foot.com_from_first() - p.heel_behind_ankle, 0.0, -0.5 * p.ankle_z};
  {
    const Vec3 upright = foot.upright_inertia();
    // The foot's long axis is AP: its longitudinal moment is about x.
    p.foot.inertia_kgm2 = {upright.z, upright.y, upright.x};
  }
  p.shank = {shank.mass, {0.0, 0.0, -shank.com_from_first()}, shank.upright_inertia()};
  p.thigh = {thigh.mass, {0.0, 0.0, -thigh.com_from_first()}, thigh.upright_inertia()};
  // LPT runs from OMPH (the lumbar joint) down to MIDH (the hips); the pelvis frame is at MIDH.
  p.pelvis = {lpt.mass, {0.0, 0.0, lpt.length - lpt.com_from_first()}, lpt.upright_inertia()};

  // HAT from the lumbar joint: middle trunk (XYPH-OMPH, CoM from XYPH), upper trunk, head,
  // both arms hanging from the shoulders.
  Composite hat;
  const double xyph = mpt.length, cerv = xyph + upt.length;
  hat.add(mpt.mass, {0.0, 0.0, xyph - mpt.com_from_first()}, mpt.upright_inertia());
  hat.add(upt.mass, {0.0, 0.0, cerv - upt.com_from_first()}, upt.upright_inertia());
  hat.add(head.mass, {0.0, 0.0, cerv + head.length - head.com_from_first()},
          head.upright_inertia());
  const double shoulder = p.shoulder_z - p.lumbar_z;
  for (const double y : {0.5 * p.shoulder_separation, -0.5 * p.shoulder_separation}) {
    hat.add(upper_arm.mass, {0.0, y, shoulder - upper_arm.com_from_first()},
            upper_arm.upright_inertia());
    hat.add(forearm.mass, {0.0, y, shoulder - upper_arm.length - forearm.com_from_first()},
            forearm.upright_inertia());
    hat.add(hand.mass,
            {0.0, y, shoulder - upper_arm.length - forearm.length - hand.com_from_first()},
            hand.upright_inertia());
  }
  p.hat = hat.about_own_com();
  return p;
}

}  // namespace stance::sim::mujoco
