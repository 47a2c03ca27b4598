// turner: the host tool of the system: simulations, demonstrations, training and the device.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamixel_check_command.hpp"
#include "flash_command.hpp"
#include "logs_command.hpp"
#include "mode_command.hpp"
#include "model_command.hpp"
#include "quantize_command.hpp"
#include "selfsup_command.hpp"
#include "servo_emulator_command.hpp"
#include "sil_commands.hpp"
#include "status_command.hpp"
#include "teleop_rig_command.hpp"
#include "train_command.hpp"
#include "trial_command.hpp"

namespace {

// A parse failure as one line: what was wrong, and the help that lists what is right.
std::string one_line_failure(const CLI::App* app, const CLI::Error& e) {
  std::string command = "turner";
  while (!app->get_subcommands().empty()) {
    app = app->get_subcommands().front();
    command += " " + app->get_name();
  }
  if (!app->get_subcommands({}).empty()) {
    const std::vector<std::string> extra = app->remaining();
    if (!extra.empty() && !extra.front().starts_with("-")) {
      return fmt::format("turner: error: unknown command '{}'; run '{} --help' for the commands\n", extra.front(),
                         command);
    }
    if (e.get_name() == "RequiredError") {
      return fmt::format("turner: error: no command given; run '{} --help' for the commands\n", command);
    }
  }
  return fmt::format("turner: error: {}; run '{} --help'\n", e.what(), command);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"turner: learning fast nonprehensile manipulation with bilateral control, on a CRANE-X7 pair"};
  app.require_subcommand(1);
  app.failure_message(one_line_failure);
  turner::cli::add_teleop_rig_command(app);
  turner::cli::add_sil_commands(app);
  turner::cli::add_train_command(app);
  turner::cli::add_quantize_command(app);
  turner::cli::add_trial_command(app);
  turner::cli::add_selfsup_commands(app);
  turner::cli::add_model_command(app);
  turner::cli::add_flash_command(app);
  turner::cli::add_logs_command(app);
  turner::cli::add_status_command(app);
  turner::cli::add_servo_emulator_command(app);
  turner::cli::add_dynamixel_check_command(app);
  turner::cli::add_mode_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "turner: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "turner: error: {}\n", e.what());
    return 1;
  } catch (...) {
    // Nothing the tool throws lands here; a library's own type would otherwise abort.
    fmt::print(stderr, "turner: error: an unexpected failure (not a std::exception); please report it\n");
    return 1;
  }
  return 0;
}
