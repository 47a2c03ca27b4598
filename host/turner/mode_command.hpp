// `turner mode MODE --serial PATH | --can IFACE [--x --y --T]`: switches the device's mode.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_mode_command(CLI::App& app);

}  // namespace turner::cli
