// The SIL world's commands: `turner collect` (the paper's 48 demonstrations), `turner
// survey` (the operator over the whole task range, or time-compressed replays) and `turner
// show` (an episode's summary and plots).
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_sil_commands(CLI::App& app);

}  // namespace turner::cli
