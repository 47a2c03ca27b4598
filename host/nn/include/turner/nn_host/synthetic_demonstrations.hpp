// Stand-in demonstrations with the structure of the paper's (Sec. V-D) until the SIL world
// records real ones: 4 pancake positions × completion times × masses × 2 trials, the first
// trial of each combination for training and the second for validation (24 + 24 with the
// defaults). The leader follows a scoop-and-carry path through key poses that depend on
// the position (x, y), timed by T (reach, slide, lift, transport, put, then hold); each
// trial varies the timing, the poses and adds tremor. The follower tracks the leader with a
// lag; its reaction torque carries the plate contact and the load of the object, the
// leader's is the opposite (eq. 2), both with sensor noise; angles are quantised to
// 4096-count encoders. The model has to learn where to go from (x, y), how fast from T,
// and when from the follower's own state: the same problem as on the real data.
#pragma once

#include <cstdint>
#include <vector>

#include "turner/nn_host/demonstrations.hpp"

namespace turner::nn_host {

struct SyntheticOptions {
  std::vector<double> completion_times_s = {4.0, 8.0, 12.0};
  std::vector<double> masses_kg = {0.03, 0.09};
  double hold_s = 1.0;  // recorded after the put
  double rate_hz = 500.0;
  std::uint64_t seed = 1;
};

DemonstrationSplit synthetic_demonstrations(const SyntheticOptions& options);

}  // namespace turner::nn_host
