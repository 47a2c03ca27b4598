#include "turner/nn_host/demonstrations.hpp"

#include <cstring>

namespace turner::nn_host {
namespace {

class Fnv1a64 {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ull;
  }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

void add(Fnv1a64& h, const std::vector<Sequence>& sequences) {
  for (const Sequence& s : sequences) {
    h.add(s.episode_id.data(), s.episode_id.size());
    const auto phase = static_cast<std::uint64_t>(s.phase);
    h.add(&phase, sizeof phase);
    h.add(s.inputs.data(), s.inputs.size() * sizeof(float));
    h.add(s.targets.data(), s.targets.size() * sizeof(float));
  }
}

}  // namespace

std::uint64_t dataset_hash(const std::vector<Sequence>& training, const std::vector<Sequence>& validation) {
  Fnv1a64 h;
  add(h, training);
  add(h, validation);
  return h.value();
}

}  // namespace turner::nn_host
