// `turner flash MODEL --serial PATH | --can IFACE`: uploads a model blob to the device's
// inactive slot, which checks, commits and activates it; shows progress and transfer rate,
// then the protocol's efficiency on this link and the model now active.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_flash_command(CLI::App& app);

}  // namespace turner::cli
