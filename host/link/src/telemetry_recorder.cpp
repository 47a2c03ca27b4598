#include "turner/link/telemetry_recorder.hpp"

#include <limits>

namespace turner::link {

void TelemetryRecorder::add(const wire::TelemetrySample& s) {
  if (last_) lost_ += static_cast<std::uint16_t>(s.sequence - *last_ - 1);
  last_ = s.sequence;
  follower_.push_back(s.follower);
  if (s.has_leader) {
    leader_.push_back(s.leader);
    ++with_leader_;
  } else {
    control::ArmResponse none;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    none.theta.fill(nan);
    none.omega.fill(nan);
    none.tau.fill(nan);
    leader_.push_back(none);
  }
}

dataset::Episode TelemetryRecorder::episode(const std::string& id, double rate_hz, const wire::TaskCommand& task,
                                            bool autonomous) const {
  dataset::Episode e;
  e.id = id;
  e.source = autonomous ? dataset::EpisodeSource::autonomous : dataset::EpisodeSource::demonstration;
  e.rate_hz = rate_hz;
  e.command = {task.x_m, task.y_m, task.completion_time_s};
  e.follower = follower_;
  e.leader = leader_;
  return e;
}

}  // namespace turner::link
