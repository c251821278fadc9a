// Rigid intruders that interact with the grains through the same contact law.
//
// DiscBody: a large disc, either Free (the projectile: integrated with gravity)
// or Driven (moves at its prescribed velocity and spin; infinite mass for the
// contact law, like a wall). PlateBody: a straight plate (segment of length L,
// optional half-thickness) always Driven at a prescribed velocity.
//
// Angles in the z-down world frame: the plate line direction is
// u = (cos beta, -sin beta), i.e. beta is the counter-clockwise angle from +x
// seen with z up (Li 2013 / design §1.2); a velocity along gamma is
// v = speed (cos gamma, sin gamma), gamma = +90 deg straight down.
//
// Every step the engine stores the force and torque the grains (and walls)
// exert on each body: fx_n, fz_n [N, per metre of thickness for discs], torque_nm
// about the body centre (tau = r_x F_z - r_z F_x, positive when it increases phi).
#pragma once

namespace drft::dem {

enum class BodyMotion { Free, Driven };

struct DiscBody {
  double radius_m = 0.01;
  double mass_kg = 1.0;        // used when Free
  double inertia_kgm2 = 1.0;   // used when Free
  BodyMotion motion = BodyMotion::Free;
  double x_m = 0.0, z_m = 0.0, phi_rad = 0.0;
  double vx_mps = 0.0, vz_mps = 0.0, omega_radps = 0.0;
  // Outputs of the last force evaluation.
  double fx_n = 0.0, fz_n = 0.0, torque_nm = 0.0;
  int grain_contacts = 0;
  bool wall_contact = false;
};

struct PlateBody {
  double length_m = 0.01;
  double half_thickness_m = 0.0;  // plate is a capsule of this half-thickness
  double beta_rad = 0.0;          // line orientation
  double x_m = 0.0, z_m = 0.0;    // centre [m]
  double vx_mps = 0.0, vz_mps = 0.0;  // prescribed velocity
  double fx_n = 0.0, fz_n = 0.0, torque_nm = 0.0;
  int grain_contacts = 0;
};

}  // namespace drft::dem
