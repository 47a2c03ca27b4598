#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

// turner dynamixel-check: the same demonstrations and autonomous trials through the SIL joint
// bus and through the firmware's Dynamixel driver against emulated servos, side by side.
void add_dynamixel_check_command(CLI::App& app);

}  // namespace turner::cli
