#include "docksim/state.h"

#include "docksim/kinematics.h"
#include "docksim/model.h"

namespace docksim {

Vec6 eta(const State& s) {
  Vec6 e;
  e << s.body.p_W, euler_from_quat(s.body.q_WB);
  return e;
}

Vec6 nu(const Model& m, const State& s) {
  // Leapfrog: the velocity at the end of the last substep is the mid-substep velocity plus
  // half a substep of the last applied acceleration (simulator.h).
  const double h = m.sim.physics_step;
  const Mat3 R = s.body.q_WB.toRotationMatrix();
  Vec6 n;
  n << R.transpose() * (s.body.v_half_W + 0.5 * h * s.body.a_W),
      R.transpose() * (s.body.w_half_W + 0.5 * h * s.body.alpha_W);
  return n;
}

}  // namespace docksim
