// Host nanoseconds of one S2SM model step with carried state, batch 1: the same inference
// code the firmware runs (common/), float32 and fixed point, for 2 × 64 (the PyTorch
// anchor's 62 µs in DESIGN.md §4), the embedded default and the paper's 8 × 200 (1.16 ms).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "../../tests/target/random_model_blob.hpp"
#include "turner/nn/embedded_default.hpp"
#include "turner/nn/fixed_lstm.hpp"
#include "turner/nn/float_lstm.hpp"

namespace {

using namespace turner;

template <typename Engine>
void BM_ModelStep(benchmark::State& state, nn::blob::Scheme scheme) {
  const nn::ModelDims d{static_cast<std::uint32_t>(state.range(0)), static_cast<std::uint32_t>(state.range(1))};
  std::vector<std::uint8_t> bytes(testing::model_blob_bytes(d, scheme));
  const auto view = nn::parse_model_blob(testing::make_random_model_blob(bytes, d, scheme, 1));
  auto engine = std::make_unique<Engine>();
  if (!view || engine->bind(*view)) {
    state.SkipWithError("model refused");
    return;
  }
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<std::array<float, nn::kInputs>> inputs(256);
  for (auto& x : inputs) {
    for (float& v : x) v = u(rng);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nn::run_step(*engine, inputs[k]).data());
    k = (k + 1) % inputs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FloatStep(benchmark::State& state) {
  BM_ModelStep<nn::FloatLstm<nn::kMaxLayers, nn::kMaxUnits>>(state, nn::blob::Scheme::float32);
}
void BM_FixedStep(benchmark::State& state) {
  BM_ModelStep<nn::FixedLstm<nn::kMaxLayers, nn::kMaxUnits>>(state, nn::blob::Scheme::int8_rows);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"layers", "units"});
  b->Args({2, 64});
  b->Args({nn::kEmbeddedDefault.layers, nn::kEmbeddedDefault.units});
  b->Args({8, 200});
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_FloatStep)->Apply(sizes);
BENCHMARK(BM_FixedStep)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
