#include "turner/nn_host/evaluation.hpp"

#include <algorithm>

namespace turner::nn_host {
namespace {

float half_range(const nn::ModelView& v, std::size_t k) {
  return 0.5f * (v.normalisation.output_max[k] - v.normalisation.output_min[k]);
}

}  // namespace

std::vector<float> predict(LoadedModel& model, const Sequence& s, InputSource source) {
  std::vector<float> out(s.steps() * nn::kOutputs);
  std::array<float, nn::kInputs> input{};
  model.reset();
  for (std::size_t k = 0; k < s.steps(); ++k) {
    std::copy(s.input(k).begin(), s.input(k).end(), input.begin());
    if (source == InputSource::fed_back && k > 0) {
      std::copy_n(out.begin() + static_cast<std::ptrdiff_t>((k - 1) * nn::kOutputs), nn::kFedBackOutputs,
                  input.begin());
    }
    const auto y = model.step(input);
    std::copy(y.begin(), y.end(), out.begin() + static_cast<std::ptrdiff_t>(k * nn::kOutputs));
  }
  return out;
}

PredictionReport evaluate(LoadedModel& model, const std::vector<Sequence>& sequences, InputSource source) {
  PredictionReport r;
  for (const Sequence& s : sequences) {
    const std::vector<float> y = predict(model, s, source);
    for (std::size_t k = 0; k < s.steps(); ++k) {
      for (std::size_t o = 0; o < nn::kOutputs; ++o) {
        const double e = static_cast<double>(y[k * nn::kOutputs + o]) - s.target(k)[o];
        r.physical[o].add(e);
        const double normalised = e / half_range(model.view(), o);
        r.all_normalised.add(normalised);
        if (o >= nn::kFedBackOutputs) r.leader_normalised.add(normalised);
      }
    }
  }
  return r;
}

ErrorStats agreement(LoadedModel& a, LoadedModel& b, const std::vector<Sequence>& sequences) {
  ErrorStats stats;
  for (const Sequence& s : sequences) {
    a.reset();
    b.reset();
    for (std::size_t k = 0; k < s.steps(); ++k) {
      a.step(s.input(k));
      b.step(s.input(k));
      const auto ya = a.output_normalised(), yb = b.output_normalised();
      for (std::size_t o = 0; o < nn::kOutputs; ++o) stats.add(static_cast<double>(ya[o]) - yb[o]);
    }
  }
  return stats;
}

std::vector<Sequence> whole_episodes(const std::vector<Sequence>& sequences) {
  std::vector<Sequence> out;
  std::copy_if(sequences.begin(), sequences.end(), std::back_inserter(out),
               [](const Sequence& s) { return s.phase == 0; });
  return out;
}

}  // namespace turner::nn_host
