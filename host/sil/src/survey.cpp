#include "turner/sil/survey.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "turner/sil/demonstration_set.hpp"

namespace turner::sil {

JointTrajectory leader_path(const dataset::Episode& episode, double time_scale) {
  // The recorded angles carry the encoders' 1.5 mrad steps, which differentiated twice would
  // be all noise: the path is averaged over 20 ms windows, every 10 ms, as a hand would
  // retrace it.
  constexpr double kStep_s = 0.01;
  constexpr double kWindow_s = 0.02;
  const double rate = episode.rate_hz;
  const auto n = episode.leader.size();
  std::vector<PerJoint<double>> q;
  for (double t = 0.0; t * rate < static_cast<double>(n); t += kStep_s) {
    const auto from = static_cast<std::size_t>(std::max(0.0, (t - kWindow_s / 2) * rate));
    const auto to = std::min(n, static_cast<std::size_t>((t + kWindow_s / 2) * rate) + 1);
    PerJoint<double> mean{};
    for (std::size_t k = from; k < to; ++k) {
      for (std::size_t i = 0; i < kJointCount; ++i) mean[i] += episode.leader[k].theta[i];
    }
    for (double& v : mean) v /= static_cast<double>(to - from);
    q.push_back(mean);
  }
  return JointTrajectory(kStep_s * time_scale, std::move(q));
}

std::vector<SurveyTrial> survey(const SurveyOptions& o, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<DemonstrationCondition> conditions;
  for (const GridPosition p : o.positions) {
    for (const double T : o.times_s) {
      for (const double m : o.masses_kg) {
        for (int trial = 1; trial <= o.trials; ++trial) {
          conditions.push_back({p, T, object_spec(ObjectKind::pancake, m), trial, dataset::Split::train});
        }
      }
    }
  }
  std::vector<SurveyTrial> results(conditions.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  for_each_in_parallel(
      conditions.size(), o.threads, true, [&](std::size_t i) -> const ObjectSpec& { return conditions[i].object; },
      [&](std::size_t i, SilSession& session) {
        const DemonstrationCondition& c = conditions[i];
        DemonstrationSpec spec = to_spec(c, o.seed);
        std::optional<JointTrajectory> replay;
        if (o.replay_from_T_s) {
          DemonstrationCondition slow = c;
          slow.commanded_T_s = *o.replay_from_T_s;
          const dataset::Episode recorded = session.demonstrate(to_spec(slow, o.seed)).episode;
          replay = leader_path(recorded, c.commanded_T_s / *o.replay_from_T_s);
          spec.replay = &*replay;
          spec.id += fmt::format("-replayed-from-T{:g}", *o.replay_from_T_s);
        }
        const DemonstrationOutcome out = session.demonstrate(spec);
        const dataset::Episode& e = out.episode;
        results[i] = {c.position,
                      c.commanded_T_s,
                      c.object.mass_kg,
                      c.trial,
                      e.success,
                      e.truth->object_on_tray,
                      e.measured_completion_time_s,
                      e.truth->object_tray_contact_s,
                      std::hypot(e.command.x_m - e.truth->x_m, e.command.y_m - e.truth->y_m),
                      o.replay_from_T_s,
                      out.object_end,
                      out.final_mode,
                      out.safe_reason};
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (progress) progress(++done, conditions.size());
      });
  return results;
}

}  // namespace turner::sil
