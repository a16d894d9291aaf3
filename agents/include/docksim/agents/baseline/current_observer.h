// docksim — an estimate of the water current from the vehicle's own motion (observations only).
//
// Each control step the observer predicts the body velocity at the new observation from the
// previous one: the controller's internal model (the vehicle file's Fossen model: mass, added
// mass, Coriolis, damping on the velocity relative to the water, restoring) integrated with RK4
// over the control step under the thrust of the rotor speeds just observed (exact for
// zero-order rotors, an approximation for first-order ones) and the current estimate c_S, held
// constant in the station frame. The innovation (observed minus predicted velocity) corrects
// c_S by a damped Gauss-Newton step, with the sensitivity d(prediction)/d(c_S) by finite
// differences. The correction is skipped where the model cannot explain the motion: near the
// station (contacts) and when the innovation is too large to be the current (an impact).
// The estimate is in the station frame S (horizontal in planar mode; 3D in 6 DOF) and assumes S
// is level (the station only yawed), as in every shipped scenario.
#pragma once

#include <span>
#include <vector>

#include "docksim/env.h"
#include "docksim/thrusters.h"

namespace docksim::agents {

struct CurrentObserverConfig {
  double gain = 0.5;                 // fraction of the Gauss-Newton step applied per control step
  double max_speed = 1.5;            // [m/s] the estimate is kept within this
  double max_innovation = 0.15;      // [m/s] larger velocity surprises (impacts) are not the current
  Vec3 near_station_min = Vec3(-3.6, -1.2, -1.2);  // [m] nose relative to the goal, S: no updates
  Vec3 near_station_max = Vec3(1.0, 1.2, 1.2);     //     inside this box (contacts likely)
  int substeps = 10;                 // RK4 steps per control step in the prediction
};

class CurrentObserver {
 public:
  CurrentObserver(const DockingEnv& env, CurrentObserverConfig config = {});
  void reset();
  // One observation (DockingEnv layout). Updates and returns the estimate.
  const Vec3& update(std::span<const float> obs);
  const Vec3& current_S() const { return c_S_; }  // [m/s]
  // The current in the body frame at attitude (phi, theta, psi) relative to S.
  Vec6 current_body(double phi, double theta, double psi) const;

 private:
  struct Sample {
    Vec6 nu = Vec6::Zero();
    Vec3 euler = Vec3::Zero();  // phi, theta, psi relative to S
    Vec6 tau = Vec6::Zero();    // thrust wrench of the observed rotor speeds
    Vec3 nose = Vec3::Zero();
  };
  Sample sample(std::span<const float> obs) const;
  Vec6 predict(const Sample& from, const Vec6& tau, const Vec3& c_S) const;

  CurrentObserverConfig cfg_;
  const HydroModel* hydro_;
  Mode mode_;
  double dt_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocation_;  // actuated thrusters' columns
  std::vector<ThrusterDef> thrusters_;  // the actuated ones, in action order
  bool have_previous_ = false;
  Sample previous_;
  Vec3 c_S_ = Vec3::Zero();
};

}  // namespace docksim::agents
