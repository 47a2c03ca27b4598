// How fast the SIL plant runs: one demonstration trial (planning, the MuJoCo world stepped at
// 2 ms, servos, the firmware's teleoperation loop with both arms' controllers, the operator),
// without cameras and with the two camera images and their judgement. The counter
// "x_real_time" is simulated seconds per wall-clock second (wall clock, because the renderer
// draws on threads of its own; run it on an idle machine).
#include <benchmark/benchmark.h>

#include "turner/sil/demonstration.hpp"
#include "turner/sil/demonstration_set.hpp"

namespace {

using namespace turner::sil;

DemonstrationCondition eight_second_condition() {
  for (const DemonstrationCondition& c : paper_demonstration_set()) {
    if (c.position == GridPosition::upper_left && c.commanded_T_s == 8.0 && c.object.mass_kg == 0.03 && c.trial == 1)
      return c;
  }
  return paper_demonstration_set().front();
}

void trial(benchmark::State& state, bool with_cameras) {
  const DemonstrationCondition c = eight_second_condition();
  SilSession session(c.object, with_cameras);
  const DemonstrationSpec spec = to_spec(c, 1);
  double simulated_s = 0.0;
  bool all_succeeded = true;
  for (auto _ : state) {
    const turner::dataset::Episode e = session.demonstrate(spec).episode;
    simulated_s += static_cast<double>(e.leader.size()) / e.rate_hz;
    all_succeeded = all_succeeded && e.success;
    benchmark::DoNotOptimize(e.leader.data());
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["trial_s"] = simulated_s / static_cast<double>(state.iterations());
  if (!all_succeeded) state.SkipWithError("the benchmark trial did not succeed");
}

void BM_SilTrial_T8_NoCameras(benchmark::State& state) { trial(state, false); }
void BM_SilTrial_T8_WithCameras(benchmark::State& state) { trial(state, true); }

BENCHMARK(BM_SilTrial_T8_NoCameras)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_SilTrial_T8_WithCameras)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
