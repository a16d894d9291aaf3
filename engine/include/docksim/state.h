// docksim — State: everything that changes during a run (MuJoCo's mjData).
//
// Which stage writes what (per physics substep, in order):
//   thrusters  -> rpm, thrust
//   current    -> current, current_W
//   hydro      -> (force applied to Bullet; nothing stored but the acceleration)
//   rigid body -> body (pose, leapfrog velocities, applied accelerations), status
// and per control step: t, step, commands.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "docksim/current.h"
#include "docksim/types.h"
#include "docksim/vehicle.h"

namespace docksim {

struct Model;  // docksim/model.h

enum class SimStatus { kOk, kDiverged };

// The vehicle started touching the station (a new contact after none in the previous substep).
struct ContactEvent {
  double t = 0.0;                   // time of the first touching substep's end [s]
  Vec3 point_W = Vec3::Zero();      // contact point on the station [m]
  Vec3 normal_W = Vec3::Zero();     // unit normal from the station towards the vehicle
  double impulse = 0.0;             // contact impulse on the hull in that substep: the momentum
                                    // change the contacts caused, |m_b (v' - v - h a)| [N s]
  double speed = 0.0;               // vehicle speed |v| (body origin) entering that substep [m/s]
  int static_index = -1;            // which Model::static_meshes entry was touched
  Vec3 axis_point_W = Vec3::Zero(); // the point of the hull's axis nearest point_W then [m]
};

// The rigid body as the integrator holds it, world frame (NED), body origin.
// Bullet's velocity is the MID-substep velocity of a leapfrog scheme (simulator.h).
struct BodyState {
  Vec3 p_W = Vec3::Zero();        // position of the body origin [m]
  Quat q_WB = Quat::Identity();   // orientation, body to world
  Vec3 v_half_W = Vec3::Zero();   // velocity at the middle of the last substep [m/s]
  Vec3 w_half_W = Vec3::Zero();   // angular velocity at the middle of the last substep [rad/s]
  Vec3 a_W = Vec3::Zero();        // linear acceleration applied in the last substep [m/s^2]
  Vec3 alpha_W = Vec3::Zero();    // angular acceleration applied in the last substep [rad/s^2]
};

struct State {
  double t = 0.0;                  // simulated time [s]
  std::int64_t step = 0;           // control steps taken
  BodyState body;
  std::vector<double> commands;    // normalised thruster commands held this step, [-1, 1]
  std::vector<double> rpm;         // rotor speeds [rpm]
  std::vector<double> thrust;      // thrusts [N]
  Vec6 tau_thrust_B = Vec6::Zero(); // thruster wrench at the end of the last substep [N, N m]
  CurrentState current;            // current process
  Vec3 current_W = Vec3::Zero();   // current velocity now [m/s]
  bool touching = false;           // in contact at the end of the last substep
  bool free_step = false;          // the last control step ran the free-water path (simulator.h)
  int free_substeps = 0;           // of its substeps, how many (all of them when free_step)
  std::vector<ContactEvent> contact_events;  // contacts that began during the last control step
  double contact_impulse = 0.0;    // sum of normal impulses over the last control step [N s]
  double max_contact_impulse = 0.0; // largest contact impulse of one substep in the last control
                                   // step, |m_b (v' - v - h a)|: normal and friction, net over the
                                   // contact points (walls squeezing a wedged hull cancel) [N s]
  double contact_time = 0.0;       // time in contact during the last control step [s] (substeps
                                   // that ended touching, times h)
  double thrust_impulse = 0.0;     // sum over substeps and thrusters of |thrust| * h since the start [N s]
  double thrust_energy = 0.0;      // work of the thrust wrench on the vehicle through the water since
                                   // the start, sum over substeps of [F; M]_B . [v_r; w]_B * h, with the
                                   // substep's held wrench and mid-substep velocities [J] (negative
                                   // while thrust opposes the motion through the water)
  CoefficientScale coefficients;   // the episode's scale factors on added mass and damping (Simulator::reset)
  SimStatus status = SimStatus::kOk;
  std::string warning;             // why status is not kOk
};

// Pose eta = [x y z phi theta psi] and body velocity nu = [u v w p q r] at time t (nu needs the
// model's physics step: the state holds the leapfrog's mid-substep velocity, simulator.h).
Vec6 eta(const State& s);
Vec6 nu(const Model& m, const State& s);

}  // namespace docksim
