// Telemetry samples into an episode of the dataset format (dataset/episode.hpp), with lost
// samples counted from gaps in their sequence numbers. Samples without the leader (idle,
// safe) record its trace as NaN: the leader is the operator's arm or the model's command,
// and in those modes there is neither.
#pragma once

#include <cstdint>

#include "turner/dataset/episode.hpp"
#include "turner/wire/messages.hpp"
#include "turner/wire/telemetry.hpp"

namespace turner::link {

class TelemetryRecorder {
 public:
  void add(const wire::TelemetrySample& sample);

  [[nodiscard]] std::size_t samples() const { return follower_.size(); }
  [[nodiscard]] std::uint64_t lost() const { return lost_; }
  [[nodiscard]] std::size_t with_leader() const { return with_leader_; }

  // The episode as recorded; rate_hz is 500 / decimation.
  [[nodiscard]] dataset::Episode episode(const std::string& id, double rate_hz, const wire::TaskCommand& task,
                                         bool autonomous) const;

 private:
  std::vector<control::ArmResponse> follower_, leader_;
  std::optional<std::uint16_t> last_;
  std::uint64_t lost_ = 0;
  std::size_t with_leader_ = 0;
};

}  // namespace turner::link
