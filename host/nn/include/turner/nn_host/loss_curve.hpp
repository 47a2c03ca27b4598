// The loss curves of a training run: a CSV (epoch, training loss, validation loss, seconds)
// and a PNG drawn from it by gnuplot, training and validation MSE on a log scale with the
// best epoch marked.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "turner/nn_host/trainer.hpp"

namespace turner::nn_host {

void write_loss_csv(const std::filesystem::path& path, const std::vector<EpochRecord>& history);

// Returns why the PNG could not be drawn (gnuplot missing or failing), or nothing.
std::optional<std::string> plot_loss_png(const std::filesystem::path& csv, const std::filesystem::path& png,
                                         std::size_t best_epoch, const std::string& title);

}  // namespace turner::nn_host
