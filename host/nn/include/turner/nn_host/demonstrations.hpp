// The demonstrations a model is trained on, split as the manifest says (Sec. V-D: 24
// training and 24 validation demonstrations), with a description and a content hash that
// go into the model's provenance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "turner/dataset/episode.hpp"
#include "turner/nn_host/sequence.hpp"

namespace turner::nn_host {

struct DemonstrationSplit {
  std::string source;  // e.g. "synthetic seed 1" or a dataset folder
  std::vector<dataset::Episode> training;
  std::vector<dataset::Episode> validation;
};

// FNV-1a over every sequence's id, phase and values, training then validation: the same
// data gives the same hash on every machine.
std::uint64_t dataset_hash(const std::vector<Sequence>& training, const std::vector<Sequence>& validation);

}  // namespace turner::nn_host
