// `turner quantize`: a float model blob to the fixed-point int8_rows blob the firmware runs,
// calibrated on the training demonstrations, with its agreement with the float model.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_quantize_command(CLI::App& app);

}  // namespace turner::cli
