#include "teleop_rig_command.hpp"

#include <fmt/core.h>

#include <memory>

#include "turner/control/controller_config.hpp"
#include "turner/sim/teleop_rig_run.hpp"

namespace turner::cli {
namespace {

struct Options {
  plant::TeleopScenario scenario;
  double duration_s = 5.0;
  double kf_scale = 1.0;
};

void run(const Options& o) {
  control::ControllerConfig config = control::paper_config();
  for (float& kf : config.gains.kf) kf *= static_cast<float>(o.kf_scale);
  const sim::TeleopRigFigures f = sim::run_teleop_rig(config, o.scenario, o.duration_s);

  fmt::print(
      "Four-channel bilateral teleoperation (eqs. 3-4) of two CRANE-X7 arms modelled by eqs. (9)-(16),\n"
      "Table I gains x{} on Kf, Table II parameters, DOB + RFOB at 2 ms, 4096-count encoders.\n"
      "The operator's hand ({} N·m/rad) takes the leader's theta1 toward {} rad within {} s; the follower's\n"
      "theta1 meets a wall at {} rad ({} N·m/rad). theta6 sweeps freely. {} s simulated.\n\n",
      o.kf_scale, o.scenario.hand_stiffness, o.scenario.hand_target_rad, o.scenario.approach_s, o.scenario.wall_rad,
      o.scenario.wall_stiffness, o.duration_s);
  if (f.contact_time_s < 0.0) {
    fmt::print("The follower never reached the wall.\n");
  } else {
    fmt::print("contact at t = {:.3f} s; before it, max |theta_l - theta_f| = {:.4f} rad\n\n", f.contact_time_s,
               f.free_motion_position_error_rad);
  }
  fmt::print(
      "steady state (mean over the last second):\n  joint   |theta_l - theta_f| [rad]   |tau_l + tau_f| [N·m]\n");
  for (std::size_t i = 0; i < f.steady_position_error_rad.size(); ++i) {
    fmt::print("  theta{}  {:>12.5f}{:>28.5f}{}\n", i + 1, f.steady_position_error_rad[i], f.steady_force_error_Nm[i],
               i == 2 ? "   (held by position control)" : "");
  }
  fmt::print("\nwhat the operator feels on theta1: {:.4f} N·m; the wall pushes the follower with {:.4f} N·m\n",
             f.hand_torque_Nm, f.wall_torque_Nm);
  fmt::print(
      "the hand stopped at theta1 = {:.4f} rad (a perfectly transparent pair: {:.4f} rad; no contact "
      "feedback: {} rad)\n",
      f.leader_theta1_rad, o.scenario.transparent_theta1(), o.scenario.hand_target_rad);
  fmt::print("rms |tau_l + tau_f| on theta1 during approach and contact: {:.4f} N·m\n", f.transient_force_rms_Nm);
}

}  // namespace

void add_teleop_rig_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "teleop-rig", "Bilateral teleoperation on the identified joint model: position tracking and force feel");
  cmd->add_option("--duration", options->duration_s, "simulated seconds")->capture_default_str();
  cmd->add_option("--wall", options->scenario.wall_rad, "theta1 angle of the follower's wall [rad]")
      ->capture_default_str();
  cmd->add_option("--wall-stiffness", options->scenario.wall_stiffness, "[N·m/rad]")->capture_default_str();
  cmd->add_option("--hand-stiffness", options->scenario.hand_stiffness, "the operator's arm impedance [N·m/rad]")
      ->capture_default_str();
  cmd->add_option("--hand-target", options->scenario.hand_target_rad, "where the hand tries to take theta1 [rad]")
      ->capture_default_str();
  cmd->add_option("--kf-scale", options->kf_scale, "multiplies Table I's force gains (0 turns the force channel off)")
      ->check(CLI::Range(0.0, 4.0))
      ->capture_default_str();
  cmd->callback([options] { run(*options); });
}

}  // namespace turner::cli
