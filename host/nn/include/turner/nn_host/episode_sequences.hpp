// From recorded episodes to the model's training sequences (Sec. V-D): the 500 Hz traces are
// down-sampled to the 50 Hz inference rate with every phase offset as its own sequence, so
// one episode gives ten sequences (×10 data). Plain decimation, no anti-alias filter: the
// model sees at run time exactly such samples of the follower's response.
//
// Episodes are checked first; a bad one stops the conversion with a message naming the
// episode and the problem (std::invalid_argument).
#pragma once

#include <vector>

#include "turner/dataset/episode.hpp"
#include "turner/nn_host/sequence.hpp"

namespace turner::nn_host {

inline constexpr double kModelRate_Hz = 50.0;  // one inference every 20 ms (Sec. IV-C)

// Throws std::invalid_argument naming the episode and what is wrong with it.
void check_episode(const dataset::Episode& episode);

// One sequence per phase offset; check_episode first.
std::vector<Sequence> to_sequences(const dataset::Episode& episode);

// All episodes' sequences, after checking that the set is not empty and that ids are unique.
// `role` ("training", "validation") goes into the messages.
std::vector<Sequence> to_sequences(const std::vector<dataset::Episode>& episodes, const char* role);

}  // namespace turner::nn_host
