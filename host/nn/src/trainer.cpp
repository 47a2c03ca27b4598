#include "turner/nn_host/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "turner/nn_host/base_yaw_rotation.hpp"
#include "turner/nn_host/bptt.hpp"
#include "turner/nn_host/random.hpp"

namespace turner::nn_host {
namespace {

// Runs work(0) … work(n − 1), each on its own thread but the first on the caller's.
void run_parallel(std::size_t n, const std::function<void(std::size_t)>& work) {
  std::vector<std::thread> threads;
  for (std::size_t k = 1; k < n; ++k) threads.emplace_back(work, k);
  if (n > 0) work(0);
  for (std::thread& t : threads) t.join();
}

std::size_t values_of(const std::vector<const SequenceData*>& sequences) {
  std::size_t n = 0;
  for (const SequenceData* s : sequences) n += static_cast<std::size_t>(s->targets.size());
  return n;
}

}  // namespace

struct Trainer::Shard {
  Bptt<float> bptt;
  Parameters<float> gradient;
  double sse = 0.0;
};

TrainingState fresh_training(const TrainConfig& config, const NetShape& shape, std::uint64_t dataset_hash) {
  TrainingState s;
  s.config = config;
  s.shape = shape;
  s.dataset_hash = dataset_hash;
  s.parameters = Parameters<float>(shape);
  initialise(s.parameters, config.seed);
  s.best = s.parameters;
  // The shuffling stream is separate from the initialisation stream.
  s.rng_state = SplitMix64(config.seed ^ 0x5EEDF00Dull).next();
  return s;
}

Trainer::Trainer(const std::vector<SequenceData>& training, const std::vector<SequenceData>& validation,
                 TrainingState state, const MinMax* normalisation)
    : training_(training), validation_(validation), state_(std::move(state)), gradient_(state_.shape) {
  if (normalisation != nullptr) normalisation_ = *normalisation;
  if (state_.config.yaw_spread_rad > 0.0) {
    if (state_.shape.inputs != nn::kInputs || state_.shape.outputs != nn::kOutputs) {
      throw std::invalid_argument("turning the sequences about the base needs the S2SM model's inputs and outputs");
    }
    if (!normalisation_) {
      throw std::invalid_argument("turning the sequences about the base needs the normalisation they were made with");
    }
  }
  for (std::size_t k = 0; k < std::max<std::size_t>(1, state_.config.threads); ++k) {
    shards_.push_back(std::make_unique<Shard>());
    shards_.back()->gradient = Parameters<float>(state_.shape);
  }
}

Trainer::~Trainer() = default;

std::vector<std::vector<const SequenceData*>> Trainer::deal(std::vector<const SequenceData*> sequences) const {
  std::stable_sort(sequences.begin(), sequences.end(),
                   [](const SequenceData* a, const SequenceData* b) { return a->inputs.cols() > b->inputs.cols(); });
  std::vector<std::vector<const SequenceData*>> dealt(shards_.size());
  for (std::size_t i = 0; i < sequences.size(); ++i) dealt[i % shards_.size()].push_back(sequences[i]);
  return dealt;
}

double Trainer::feedback_in_epoch(std::size_t epoch) const {
  const std::size_t warmup = state_.config.feedback_warmup_epochs;
  const double ramp = warmup == 0 ? 1.0 : std::min(1.0, static_cast<double>(epoch - 1) / static_cast<double>(warmup));
  return state_.config.feedback * ramp;
}

std::vector<SequenceData> Trainer::with_training_noise(const std::vector<const SequenceData*>& batch) const {
  const TrainConfig& c = state_.config;
  const auto follower = static_cast<Eigen::Index>(state_.shape.fed_back);
  std::vector<SequenceData> noisy;
  noisy.reserve(batch.size());
  for (const SequenceData* s : batch) {
    const auto index = static_cast<std::uint64_t>(s - training_.data());
    SplitMix64 rng(c.seed ^ (0x4E015Eull + 0x100000001B3ull * (state_.epoch + 1)) ^
                   (0x9E3779B97F4A7C15ull * (index + 1)));
    SequenceData n = *s;
    // Drawn in this order: the offsets of x and y, one offset per follower input, the white
    // noise step by step, then the angle of the turn about the base, applied to the noisy
    // sequence.
    if (c.position_noise > 0.0) {
      for (Eigen::Index i = follower; i < std::min<Eigen::Index>(n.inputs.rows(), follower + 2); ++i) {
        n.inputs.row(i).array() += static_cast<float>(c.position_noise * rng.gaussian());
      }
    }
    if (c.offset_noise > 0.0) {
      for (Eigen::Index i = 0; i < follower; ++i)
        n.inputs.row(i).array() += static_cast<float>(c.offset_noise * rng.gaussian());
    }
    if (c.input_noise > 0.0) {
      const auto sigma = static_cast<float>(c.input_noise);
      for (Eigen::Index t = 0; t < n.inputs.cols(); ++t) {
        for (Eigen::Index i = 0; i < follower; ++i) n.inputs(i, t) += sigma * static_cast<float>(rng.gaussian());
      }
    }
    if (c.yaw_spread_rad > 0.0) rotate_about_base(n, *normalisation_, rng.uniform(-c.yaw_spread_rad, c.yaw_spread_rad));
    noisy.push_back(std::move(n));
  }
  return noisy;
}

double Trainer::batch_gradient(const std::vector<const SequenceData*>& clean, float feedback) {
  const TrainConfig& c = state_.config;
  std::vector<SequenceData> noisy;
  std::vector<const SequenceData*> batch = clean;
  if (c.input_noise > 0.0 || c.position_noise > 0.0 || c.offset_noise > 0.0 || c.yaw_spread_rad > 0.0) {
    noisy = with_training_noise(clean);
    for (std::size_t i = 0; i < noisy.size(); ++i) batch[i] = &noisy[i];
  }
  const auto dealt = deal(batch);
  const double values = static_cast<double>(values_of(batch));
  // The whole mini-batch's mean length, so that its weighted values still add up to `values`.
  const double reference = c.equal_sequences ? mean_steps(batch) : 0.0;
  run_parallel(shards_.size(), [&](std::size_t k) {
    Shard& shard = *shards_[k];
    shard.gradient.set_zero();
    shard.sse = 0.0;
    if (dealt[k].empty()) return;
    const Batch<float> b = make_batch<float>(dealt[k], reference);
    shard.sse = static_cast<double>(shard.bptt.forward(state_.parameters, b, feedback));
    shard.bptt.backward(state_.parameters, b, feedback, static_cast<float>(1.0 / values), shard.gradient,
                        state_.config.through_feedback);
  });
  gradient_.set_zero();
  double sse = 0.0;
  for (const auto& shard : shards_) {
    std::span<float> g = gradient_.flat();
    const std::span<const float> add = shard->gradient.flat();
    for (std::size_t i = 0; i < g.size(); ++i) g[i] += add[i];
    sse += shard->sse;
  }
  return sse / values;
}

double Trainer::loss(const Parameters<float>& parameters, const std::vector<SequenceData>& sequences) {
  const auto feedback = static_cast<float>(state_.config.feedback);
  double reference = 0.0;
  if (state_.config.equal_sequences) {
    std::vector<const SequenceData*> all;
    for (const SequenceData& s : sequences) all.push_back(&s);
    reference = mean_steps(all);
  }
  double sse = 0.0;
  std::size_t values = 0;
  for (std::size_t first = 0; first < sequences.size(); first += state_.config.batch_size) {
    std::vector<const SequenceData*> batch;
    for (std::size_t i = first; i < std::min(sequences.size(), first + state_.config.batch_size); ++i) {
      batch.push_back(&sequences[i]);
    }
    const auto dealt = deal(batch);
    run_parallel(shards_.size(), [&](std::size_t k) {
      Shard& shard = *shards_[k];
      shard.sse = 0.0;
      if (dealt[k].empty()) return;
      shard.sse = static_cast<double>(shard.bptt.forward(parameters, make_batch<float>(dealt[k], reference), feedback));
    });
    for (const auto& shard : shards_) sse += shard->sse;
    values += values_of(batch);
  }
  return sse / static_cast<double>(values);
}

EpochRecord Trainer::run_epoch() {
  const auto start = std::chrono::steady_clock::now();
  std::vector<const SequenceData*> order;
  for (const SequenceData& s : training_) order.push_back(&s);
  SplitMix64 rng(state_.rng_state);
  rng.shuffle(order);
  state_.rng_state = rng.state();

  const AdamConfig adam{.learning_rate = state_.config.learning_rate};
  const auto feedback = static_cast<float>(feedback_in_epoch(state_.epoch + 1));
  double weighted_loss = 0.0;
  double values = 0.0;
  for (std::size_t first = 0; first < order.size(); first += state_.config.batch_size) {
    const std::vector<const SequenceData*> batch(
        order.begin() + static_cast<std::ptrdiff_t>(first),
        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), first + state_.config.batch_size)));
    const double batch_values = static_cast<double>(values_of(batch));
    weighted_loss += batch_gradient(batch, feedback) * batch_values;
    values += batch_values;
    if (state_.config.clip_norm > 0.0) {
      double norm2 = 0.0;
      for (const float g : gradient_.flat()) norm2 += static_cast<double>(g) * g;
      const double norm = std::sqrt(norm2);
      if (norm > state_.config.clip_norm) {
        const auto scale = static_cast<float>(state_.config.clip_norm / norm);
        for (float& g : gradient_.flat()) g *= scale;
      }
    }
    adam_step(adam, state_.adam, state_.parameters.flat(), gradient_.flat());
  }

  EpochRecord record;
  record.epoch = ++state_.epoch;
  record.training_loss = weighted_loss / values;
  record.validation_loss = loss(state_.parameters, validation_);
  if (record.validation_loss < state_.best_validation_loss) {
    state_.best_validation_loss = record.validation_loss;
    state_.best_epoch = state_.epoch;
    state_.best = state_.parameters;
  }
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state_.history.push_back(record);
  return record;
}

bool Trainer::finished() const {
  return state_.epoch >= state_.config.max_epochs || state_.epoch - state_.best_epoch >= state_.config.patience;
}

}  // namespace turner::nn_host
