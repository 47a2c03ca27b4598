// `turner model info FILE`: what a model blob holds, whether it parses, and its self-test.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_model_command(CLI::App& app);

}  // namespace turner::cli
