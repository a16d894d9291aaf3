// docksim — vehicle definition (constant data, loaded from assets/vehicles/*.yaml).
//
// Sign convention (docksim, Fossen 2011): every matrix below appears on the LEFT-hand side of
//   (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau
// so added mass and damping coefficients are positive for a physical, dissipative vehicle.
// UUV Simulator lists damping with negative signs and uses a z-up body frame (x forward,
// y port, z up); a vehicle file that says `convention: uuv` is read in that form and converted.
// All vectors and matrices stored here are in the SNAME body frame about the body origin.
#pragma once

#include <string>
#include <vector>

#include "docksim/sensor_def.h"
#include "docksim/thrusters.h"  // ThrusterDef, RotorDynamicsDef
#include "docksim/types.h"

namespace docksim {

// How the linear forward-speed damping term scales with surge speed u.
//   kSigned:   D_fwd * u     (UUV Simulator; can make damping negative when reversing)
//   kAbsolute: D_fwd * |u|   (damps reverse motion like forward motion)
enum class ForwardSpeedTerm { kSigned, kAbsolute };

// Collision / looks shape of the hull: a cylinder along body x with hemispherical ends
// (a capsule) of the given overall length and diameter, centred at hull_center_B.
struct HullDef {
  double length = 0.0;            // overall length [m]
  double diameter = 0.0;          // [m]
  Vec3 center_B = Vec3::Zero();   // centre of the hull in the body frame [m]
};

// D(nu_r) = D_l + s(u_r) D_u + D_n(nu_r),  D_n(nu_r)_ij = D_q,ij |nu_r,j|  (hydrodynamics.h)
struct DampingDef {
  Mat6 linear = Mat6::Zero();          // D_l [N s/m, N s, N m s]
  Mat6 forward_speed = Mat6::Zero();   // D_u: multiplies u_r or |u_r| (see term) [N s^2/m^2 ...]
  ForwardSpeedTerm forward_speed_term = ForwardSpeedTerm::kSigned;
  Mat6 quadratic = Mat6::Zero();       // D_q [N s^2/m^2, N s^2, N m s^2]
};

// Scale factors on a vehicle's hydrodynamic coefficients (a scenario's `coefficients:`, drawn per
// episode for domain randomisation): the added mass M_A times added_mass; the linear,
// forward-speed and quadratic damping D_l, D_u, D_q times damping. 1, 1: the vehicle file's.
struct CoefficientScale {
  double added_mass = 1.0;
  double damping = 1.0;
  bool operator==(const CoefficientScale&) const = default;
  bool nominal() const { return *this == CoefficientScale{}; }
};

struct VehicleDef {
  std::string name;
  std::string source_file;                 // file it was loaded from (for messages)
  double mass = 0.0;                       // m [kg]
  Mat3 inertia_G = Mat3::Zero();           // I_g: inertia about the CG, body axes [kg m^2]
  Vec3 r_BoG_B = Vec3::Zero();             // centre of gravity in the body frame [m]
  Vec3 r_BoB_B = Vec3::Zero();             // centre of buoyancy in the body frame [m]
  double volume = 0.0;                     // displaced volume [m^3]
  bool neutrally_buoyant = false;          // buoyancy force := weight (UUV Simulator's flag)
  Mat6 added_mass = Mat6::Zero();          // M_A [kg, kg m, kg m^2]
  DampingDef damping;
  std::vector<ThrusterDef> thrusters;
  HullDef hull;
  Vec3 nose_B = Vec3::Zero();              // nose tip in the body frame [m]
  std::vector<SensorDef> sensors;          // range sensors mounted on the body (may be empty)
};

// Mass of the rigid body about the body origin (Fossen 2011, eq. 3.44):
//   M_RB = [ m I3        -m S(r_g) ]
//          [ m S(r_g)     I_o      ],   I_o = I_g - m S(r_g)^2
Mat6 rigid_body_mass(const VehicleDef& v);

// Weight W = m g and buoyancy B = rho g V (B = W if neutrally buoyant) [N].
struct Weights {
  double weight = 0.0;
  double buoyancy = 0.0;
};
Weights weight_and_buoyancy(const VehicleDef& v, double water_density, double gravity);

// Thrust allocation matrix (6 x n_thrusters): column i is [d_i; p_i x d_i], the body wrench
// of one newton of thrust from thruster i.
Eigen::Matrix<double, 6, Eigen::Dynamic> thrust_allocation(const VehicleDef& v);

// Steady surge speed u > 0 where `thrust` [N] along +x balances the surge damping
// (D_l,11 u + D_u,11 |u| u + D_q,11 u^2, diagonal terms only) [m/s].
double steady_surge_speed(const VehicleDef& v, double thrust);

// Reads a vehicle YAML file (format in assets/vehicles/README.md). Throws LoadError.
// Non-fatal findings (e.g. damping that turns negative in the speed range) go to warnings.
VehicleDef load_vehicle(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace docksim
