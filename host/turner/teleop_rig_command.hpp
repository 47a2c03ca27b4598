// `turner teleop-rig`: four-channel teleoperation on the identified joint model, with the
// figures of eqs. (1) and (2).
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_teleop_rig_command(CLI::App& app);

}  // namespace turner::cli
