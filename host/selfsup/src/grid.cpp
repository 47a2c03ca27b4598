#include "turner/selfsup/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "turner/sil/demonstration_set.hpp"

namespace turner::selfsup {

std::string pattern_key(const Pattern& p) {
  const std::string object = p.object.kind == sil::ObjectKind::pancake
                                 ? fmt::format("{:.0f}g", p.object.mass_kg * 1000.0)
                                 : std::string(sil::object_name(p.object.kind));
  return fmt::format("{}-T{:g}-{}", sil::position_name(p.position), p.T_s, object);
}

bool is_demonstrated(const Pattern& p) {
  const bool position = std::find(sil::kDemonstratedPositions.begin(), sil::kDemonstratedPositions.end(), p.position) !=
                        sil::kDemonstratedPositions.end();
  return position && (p.T_s == 4.0 || p.T_s == 8.0 || p.T_s == 12.0);
}

std::vector<Pattern> grid(const std::vector<sil::GridPosition>& positions, const std::vector<double>& times_s,
                          const std::vector<sil::ObjectSpec>& objects) {
  std::vector<Pattern> out;
  for (const sil::ObjectSpec& o : objects) {
    for (const double T : times_s) {
      for (const sil::GridPosition p : positions) out.push_back({p, T, o});
    }
  }
  return out;
}

PlannedTrial plan_trial(const std::string& stage, const Pattern& p, int attempt) {
  return {fmt::format("{}/{}-{}", stage, pattern_key(p), attempt), p, attempt};
}

sil::AutonomousSpec to_spec(const PlannedTrial& t, std::uint64_t run_seed) {
  const std::uint64_t seed = sil::episode_seed(run_seed, fmt::format("{}-{}", pattern_key(t.pattern), t.attempt));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> turn(0.0, 6.283185307179586);
  sil::AutonomousSpec s;
  s.id = t.id;
  const sil::PlanarPosition at = sil::grid_position(t.pattern.position);
  s.position = {at.x_m + 0.003 * normal(rng), at.y_m + 0.003 * normal(rng)};
  s.object_yaw_rad = turn(rng);
  s.commanded_T_s = t.pattern.T_s;
  s.seed = seed;
  return s;
}

}  // namespace turner::selfsup
