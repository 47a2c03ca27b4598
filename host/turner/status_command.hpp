// `turner status --serial PATH | --can IFACE`: the device, its mode, model and loop figures.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_status_command(CLI::App& app);

}  // namespace turner::cli
