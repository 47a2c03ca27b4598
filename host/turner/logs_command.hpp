// `turner logs --out EPISODE.h5 --serial PATH | --can IFACE`: streams the device's telemetry
// for a while (optionally in a mode it switches to and back out of) and writes it as an
// episode; lost samples are counted from the sequence numbers.
#pragma once

#include <CLI/CLI.hpp>

namespace turner::cli {

void add_logs_command(CLI::App& app);

}  // namespace turner::cli
