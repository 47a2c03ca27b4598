#include "turner/nn_host/checkpoint.hpp"

#include <algorithm>
#include <cstring>

#include "turner/codec/crc32.hpp"
#include "turner/nn_host/byte_io.hpp"

namespace turner::nn_host {
namespace {

constexpr std::uint32_t kMagic = 0x434E5254u;  // "TRNC"
// Version 2 added the training noise (input, position, offset), version 3 the turn about the
// base, version 4 the equal weighting of sequences; older checkpoints were trained without them.
constexpr std::uint32_t kVersion = 4;

void put_shape(ByteWriter& w, const NetShape& s) {
  for (const std::size_t v : {s.inputs, s.outputs, s.fed_back, s.layers, s.units}) w.put<std::uint64_t>(v);
}

NetShape get_shape(ByteReader& r) {
  NetShape s;
  for (std::size_t* v : {&s.inputs, &s.outputs, &s.fed_back, &s.layers, &s.units}) *v = r.get<std::uint64_t>();
  return s;
}

}  // namespace

void save_checkpoint(const TrainingState& s, const std::filesystem::path& path) {
  ByteWriter w;
  w.put(kMagic);
  w.put(kVersion);
  const TrainConfig& c = s.config;
  for (const std::size_t v :
       {c.layers, c.units, c.batch_size, c.max_epochs, c.patience, c.threads, c.feedback_warmup_epochs}) {
    w.put<std::uint64_t>(v);
  }
  for (const double v :
       {c.learning_rate, c.feedback, c.clip_norm, c.input_noise, c.position_noise, c.offset_noise, c.yaw_spread_rad}) {
    w.put(v);
  }
  w.put<std::uint8_t>(c.equal_sequences ? 1 : 0);
  w.put(c.seed);
  put_shape(w, s.shape);
  w.put(s.dataset_hash);
  w.put(s.rng_state);
  w.put<std::uint64_t>(s.epoch);
  w.put<std::uint64_t>(s.best_epoch);
  w.put(s.best_validation_loss);
  w.put(s.adam.steps);
  w.put_array(s.parameters.flat());
  w.put_array(s.best.flat());
  w.put_array(std::span<const float>(s.adam.m));
  w.put_array(std::span<const float>(s.adam.v));
  w.put<std::uint64_t>(s.history.size());
  for (const EpochRecord& e : s.history) {
    w.put<std::uint64_t>(e.epoch);
    w.put(e.training_loss);
    w.put(e.validation_loss);
    w.put(e.seconds);
  }
  w.put(codec::crc32(w.bytes()));
  write_file_atomically(path.string(), w.bytes());
}

TrainingState load_checkpoint(const std::filesystem::path& path) {
  const std::string what = "checkpoint " + path.string();
  const std::vector<std::uint8_t> bytes = read_file(path.string());
  if (bytes.size() < 12) throw std::runtime_error(what + ": is too short to be a checkpoint");
  ByteReader header(bytes, what);
  if (header.get<std::uint32_t>() != kMagic) throw std::runtime_error(what + ": is not a turner training checkpoint");
  const auto version = header.get<std::uint32_t>();
  if (version < 1 || version > kVersion) {
    throw std::runtime_error(what + ": was written by another version of turner: start the training afresh");
  }
  const std::span<const std::uint8_t> body(bytes.data(), bytes.size() - 4);
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), 4);
  if (codec::crc32(body) != stored) {
    throw std::runtime_error(what + ": fails its CRC-32 check (damaged or cut short): delete it to start afresh");
  }

  ByteReader r(body, what);
  r.get<std::uint32_t>();
  r.get<std::uint32_t>();
  TrainingState s;
  TrainConfig& c = s.config;
  for (std::size_t* v :
       {&c.layers, &c.units, &c.batch_size, &c.max_epochs, &c.patience, &c.threads, &c.feedback_warmup_epochs}) {
    *v = r.get<std::uint64_t>();
  }
  for (double* v : {&c.learning_rate, &c.feedback, &c.clip_norm}) *v = r.get<double>();
  if (version >= 2) {
    c.input_noise = r.get<double>();
    c.position_noise = r.get<double>();
    c.offset_noise = r.get<double>();
  }
  if (version >= 3) c.yaw_spread_rad = r.get<double>();
  if (version >= 4) c.equal_sequences = r.get<std::uint8_t>() != 0;
  c.seed = r.get<std::uint64_t>();
  s.shape = get_shape(r);
  s.dataset_hash = r.get<std::uint64_t>();
  s.rng_state = r.get<std::uint64_t>();
  s.epoch = r.get<std::uint64_t>();
  s.best_epoch = r.get<std::uint64_t>();
  s.best_validation_loss = r.get<double>();
  s.adam.steps = r.get<std::uint64_t>();
  s.parameters = Parameters<float>(s.shape);
  s.best = Parameters<float>(s.shape);
  const auto parameters = r.get_array<float>(s.parameters.size());
  const auto best = r.get_array<float>(s.best.size());
  std::copy(parameters.begin(), parameters.end(), s.parameters.flat().begin());
  std::copy(best.begin(), best.end(), s.best.flat().begin());
  s.adam.m = r.get_array<float>();
  s.adam.v = r.get_array<float>();
  const auto records = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < records; ++k) {
    EpochRecord e;
    e.epoch = r.get<std::uint64_t>();
    e.training_loss = r.get<double>();
    e.validation_loss = r.get<double>();
    e.seconds = r.get<double>();
    s.history.push_back(e);
  }
  return s;
}

}  // namespace turner::nn_host
