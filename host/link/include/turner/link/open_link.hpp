// The --serial PATH [--baud N] | --can IFACE choice every device command offers.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "turner/link/host_transport.hpp"

namespace turner::link {

struct LinkOptions {
  std::string serial;
  int baud = 921600;
  std::string can;
};

void add_link_options(CLI::App& command, LinkOptions& options);

// Throws std::runtime_error (one line, what to check) when the link cannot be opened.
std::unique_ptr<HostTransport> open_link(const LinkOptions& options);

}  // namespace turner::link
