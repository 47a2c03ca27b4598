#include "turner/nn_host/parameters.hpp"

#include <cmath>

#include "turner/nn_host/random.hpp"

namespace turner::nn_host {

template <typename S>
void initialise(Parameters<S>& p, std::uint64_t seed) {
  SplitMix64 rng(seed);
  const double k = 1.0 / std::sqrt(static_cast<double>(p.shape().units));
  for (S& v : p.flat()) v = static_cast<S>(rng.uniform(-k, k));
  const auto h = static_cast<Eigen::Index>(p.shape().units);
  for (std::size_t l = 0; l < p.shape().layers; ++l) p.b(l).segment(h, h).array() += S(1);
}

template void initialise(Parameters<float>&, std::uint64_t);
template void initialise(Parameters<double>&, std::uint64_t);

}  // namespace turner::nn_host
