// Host nanoseconds of one 2 ms control tick of both arms (8 joints each): the same code the
// firmware runs. Inputs are a prepared random walk, so the branch pattern is realistic.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "turner/control/bilateral_controller.hpp"

namespace {

using namespace turner;

void BM_BilateralTick(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> step(-0.002f, 0.002f);
  constexpr int kInputs = 4096;
  std::vector<PerJoint<float>> leader(kInputs), follower(kInputs);
  PerJoint<float> l{}, f{};
  for (int k = 0; k < kInputs; ++k) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      l[i] += step(rng);
      f[i] += step(rng);
    }
    leader[static_cast<std::size_t>(k)] = l;
    follower[static_cast<std::size_t>(k)] = f;
  }
  static control::BilateralController controller;
  if (controller.configure(control::paper_config())) {
    state.SkipWithError("paper configuration refused");
    return;
  }
  controller.reset(leader[0], follower[0]);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.tick(leader[k], follower[k]));
    k = (k + 1) % kInputs;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BilateralTick);

void BM_FollowerTickAutonomous(benchmark::State& state) {
  static control::BilateralController controller;
  if (controller.configure(control::paper_config())) {
    state.SkipWithError("paper configuration refused");
    return;
  }
  control::ArmResponse command{};
  PerJoint<float> theta{};
  float t = 0.0f;
  for (auto _ : state) {
    t += 0.002f;
    command.theta[0] = 0.1f * t;
    theta[0] = 0.099f * t;
    benchmark::DoNotOptimize(controller.tick_follower(command, theta));
  }
}
BENCHMARK(BM_FollowerTickAutonomous);

}  // namespace

BENCHMARK_MAIN();
