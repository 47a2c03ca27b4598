#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace turner::cli {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      terminal_(isatty(fileno(stderr)) != 0) {}

void Progress::update(std::size_t done) {
  // Work already done when the bar started (a resumed stage) does not count toward the rate.
  if (!baseline_) baseline_ = done;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  if (!terminal_) {
    const std::size_t tenth = static_cast<std::size_t>(fraction * 10.0);
    if (tenth == last_printed_ && done != total_) return;
    last_printed_ = tenth;
  }
  const int width = 30;
  const int filled = static_cast<int>(fraction * width);
  const std::size_t now = done - std::min(done, *baseline_);
  const double left = now > 0 ? elapsed * static_cast<double>(total_ - done) / static_cast<double>(now) : 0.0;
  fmt::print(stderr, "{}{} [{}{}] {}/{} {:.0f} s elapsed, {}{}", terminal_ ? "\r" : "", label_,
             std::string(filled, '#'), std::string(width - filled, ' '), done, total_, elapsed,
             now > 0 ? fmt::format("{:.0f} s left", left) : std::string("estimating"), terminal_ ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (terminal_) fmt::print(stderr, "\n");
}

}  // namespace turner::cli
