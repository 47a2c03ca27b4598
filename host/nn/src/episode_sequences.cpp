#include "turner/nn_host/episode_sequences.hpp"

#include <fmt/core.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "turner/nn/s2sm_io.hpp"

namespace turner::nn_host {
namespace {

[[noreturn]] void refuse(const dataset::Episode& e, const std::string& problem) {
  throw std::invalid_argument(fmt::format("episode '{}': {}", e.id.empty() ? "(no id)" : e.id, problem));
}

std::size_t decimation(const dataset::Episode& e) {
  return static_cast<std::size_t>(std::lround(e.rate_hz / kModelRate_Hz));
}

void check_arm(const dataset::Episode& e, const std::vector<control::ArmResponse>& arm, const char* name) {
  for (std::size_t n = 0; n < arm.size(); ++n) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const control::ArmResponse& s = arm[n];
      const char* quantity = !std::isfinite(s.theta[i])   ? "theta"
                             : !std::isfinite(s.omega[i]) ? "omega"
                             : !std::isfinite(s.tau[i])   ? "tau"
                                                          : nullptr;
      if (quantity != nullptr) {
        refuse(e, fmt::format("{} {} of joint {} at sample {} is not finite: the recording is corrupt; record it "
                              "again or leave it out",
                              name, quantity, i + 1, n));
      }
    }
  }
}

}  // namespace

void check_episode(const dataset::Episode& e) {
  if (e.id.empty()) refuse(e, "has no id: every episode needs a unique id");
  if (!std::isfinite(e.rate_hz) || e.rate_hz < kModelRate_Hz ||
      std::abs(e.rate_hz / kModelRate_Hz - std::round(e.rate_hz / kModelRate_Hz)) > 1e-9) {
    refuse(e, fmt::format("its sample rate {} Hz is not a whole multiple of the model's {} Hz: resample it to 500 Hz",
                          e.rate_hz, kModelRate_Hz));
  }
  if (e.leader.size() != e.follower.size()) {
    refuse(e, fmt::format("the leader has {} samples and the follower {}: both arms must be sampled together",
                          e.leader.size(), e.follower.size()));
  }
  const std::size_t factor = decimation(e);
  if (e.follower.size() < 2 * factor) {
    refuse(e, fmt::format("has {} samples, fewer than the {} that give one 50 Hz step: it is too short to learn from",
                          e.follower.size(), 2 * factor));
  }
  if (!std::isfinite(e.command.x_m) || !std::isfinite(e.command.y_m)) {
    refuse(e, "its commanded position (x, y) is not finite: fix the start-image detection or leave it out");
  }
  if (!std::isfinite(e.command.completion_time_s) || e.command.completion_time_s <= 0.0) {
    refuse(e,
           fmt::format("its commanded completion time T = {} s is not a positive number", e.command.completion_time_s));
  }
  check_arm(e, e.leader, "leader");
  check_arm(e, e.follower, "follower");
}

std::vector<Sequence> to_sequences(const dataset::Episode& e) {
  check_episode(e);
  const std::size_t factor = decimation(e);
  const nn::TaskCommand command{static_cast<float>(e.command.x_m), static_cast<float>(e.command.y_m),
                                static_cast<float>(e.command.completion_time_s)};
  std::vector<Sequence> out;
  for (std::size_t phase = 0; phase < factor; ++phase) {
    const std::size_t samples = (e.follower.size() - phase + factor - 1) / factor;
    if (samples < 2) continue;
    Sequence s;
    s.episode_id = e.id;
    s.phase = phase;
    s.inputs.resize((samples - 1) * nn::kInputs);
    s.targets.resize((samples - 1) * nn::kOutputs);
    for (std::size_t k = 0; k + 1 < samples; ++k) {
      const std::size_t now = phase + k * factor;
      const std::size_t next = now + factor;
      nn::pack_input(e.follower[now], command,
                     std::span<float, nn::kInputs>(s.inputs.data() + k * nn::kInputs, nn::kInputs));
      float* const target = s.targets.data() + k * nn::kOutputs;
      nn::pack_response(e.follower[next], std::span<float, nn::kResponseValues>(target, nn::kResponseValues));
      nn::pack_response(e.leader[next],
                        std::span<float, nn::kResponseValues>(target + nn::kResponseValues, nn::kResponseValues));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Sequence> to_sequences(const std::vector<dataset::Episode>& episodes, const char* role) {
  if (episodes.empty()) {
    throw std::invalid_argument(fmt::format("the {} set has no episodes: the manifest must list at least one", role));
  }
  std::set<std::string> ids;
  std::vector<Sequence> out;
  for (const dataset::Episode& e : episodes) {
    if (!ids.insert(e.id).second) refuse(e, fmt::format("appears twice in the {} set: ids must be unique", role));
    for (Sequence& s : to_sequences(e)) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace turner::nn_host
