// Printing how well a model predicts the leader's response on whole episodes (evaluation.hpp).
#pragma once

#include <string>
#include <vector>

#include "turner/nn_host/evaluation.hpp"

namespace turner::cli {

// Per learned joint: RMS error of the predicted leader θ, θ̇ and τ; then the normalised
// RMS and maximum of the leader outputs, for recorded and fed-back inputs.
void print_leader_prediction(nn_host::LoadedModel& model, const std::vector<nn_host::Sequence>& episodes,
                             const std::string& title);

}  // namespace turner::cli
