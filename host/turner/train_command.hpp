// `turner train`: trains the S2SM model (Sec. V-A) on demonstrations; writes checkpoints,
// loss curves and the best epoch's float model blob to a folder, resumable.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_train_command(CLI::App& app);

}  // namespace turner::cli
