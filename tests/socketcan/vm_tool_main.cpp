// The device commands of the turner tool (the same sources) in an executable without the
// SIL world and the trainer, so that the SocketCAN test VM's initramfs needs few libraries.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <stdexcept>

#include "flash_command.hpp"
#include "logs_command.hpp"
#include "mode_command.hpp"
#include "status_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"turner (device commands)"};
  app.require_subcommand(1);
  turner::cli::add_flash_command(app);
  turner::cli::add_logs_command(app);
  turner::cli::add_status_command(app);
  turner::cli::add_mode_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "turner: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "turner: {}\n", e.what());
    return 1;
  }
  return 0;
}
