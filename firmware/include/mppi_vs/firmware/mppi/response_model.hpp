// The robot's response to a velocity command in the MPPI rollouts
// (MppiParams::lag_s, accel_v, accel_w): per step of dt the executed twist
// moves towards the command by the share 1 - exp(-dt / lag_s) of the gap
// (the exact discretization of a first-order lag under a command held over
// the step), each component by at most accel * dt. Per block of L lanes.
#pragma once

#include "mppi_vs/firmware/mppi/params.hpp"

namespace mppi_vs::mppi {

struct ResponseModel {
  float gain = 1.0f;         ///< 1 - exp(-dt / lag_s); 1 without a lag
  float max_change[6] = {};  ///< accel_v dt (translation), accel_w dt (rotation) [m/s, rad/s]

  static ResponseModel of(const MppiParams& p) {
    ResponseModel m;
    m.gain = p.lag_s > 0.0f ? 1.0f - dmath::exp(-p.dt / p.lag_s) : 1.0f;
    for (int j = 0; j < 6; ++j) m.max_change[j] = (j < 3 ? p.accel_v : p.accel_w) * p.dt;
    return m;
  }

  /// One step: executed [m/s, rad/s] towards the commands v.
  template <int L>
  void step(const float (&v)[6][L], float (&executed)[6][L]) const {
    const float g = gain;
    for (int j = 0; j < 6; ++j) {
      const float a = max_change[j];
      for (int l = 0; l < L; ++l) {
        const float d = g * (v[j][l] - executed[j][l]);
        executed[j][l] += d < -a ? -a : (d > a ? a : d);
      }
    }
  }
};

}  // namespace mppi_vs::mppi
