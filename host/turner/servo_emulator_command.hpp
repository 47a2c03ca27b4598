#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

// turner servo-emulator: the SIL arms' Dynamixel buses on two pseudo-terminals, for a
// firmware build with the Dynamixel HAL (turner-device --plant dynamixel, a board under QEMU).
void add_servo_emulator_command(CLI::App& app);

}  // namespace turner::cli
