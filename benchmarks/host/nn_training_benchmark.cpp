// Trainer throughput in sequence-steps per second: one epoch of one mini-batch of sequences
// of 400 steps, full BPTT with the S2SM feedback and an Adam update, on the trainer's default
// two threads. Mini-batches of 100: the conditions of the PyTorch anchor in DESIGN.md §4
// (11.7 K seq-steps/s for 2 × 64, 371 for 8 × 200); of 25 on 2 × 128: the embedded preset's
// training, 12 or 13 columns per thread and step.
#include <benchmark/benchmark.h>

#include <random>

#include "turner/nn_host/trainer.hpp"

namespace {

using namespace turner::nn_host;

std::vector<SequenceData> random_sequences(std::size_t count, Eigen::Index steps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<SequenceData> out(count);
  for (SequenceData& s : out) {
    s.inputs = Eigen::MatrixXf::NullaryExpr(turner::nn::kInputs, steps, [&] { return u(rng); });
    s.targets = Eigen::MatrixXf::NullaryExpr(turner::nn::kOutputs, steps, [&] { return u(rng); });
  }
  return out;
}

void BM_TrainingBatch(benchmark::State& state) {
  const auto kBatch = static_cast<std::size_t>(state.range(3));
  constexpr Eigen::Index kSteps = 400;
  const auto training = random_sequences(kBatch, kSteps);
  const auto validation = random_sequences(1, 1);
  TrainConfig config;
  config.layers = static_cast<std::size_t>(state.range(0));
  config.units = static_cast<std::size_t>(state.range(1));
  config.threads = static_cast<std::size_t>(state.range(2));
  config.batch_size = kBatch;
  config.max_epochs = 1u << 30;
  Trainer trainer(training, validation, fresh_training(config, NetShape::s2sm(config.layers, config.units), 0));
  for (auto _ : state) benchmark::DoNotOptimize(trainer.run_epoch());
  state.counters["seq_steps_per_s"] = benchmark::Counter(
      static_cast<double>(kBatch * kSteps) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrainingBatch)
    ->ArgNames({"layers", "units", "threads", "batch"})
    ->Args({2, 64, 2, 100})
    ->Args({8, 200, 2, 100})
    ->Args({2, 128, 2, 25})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
