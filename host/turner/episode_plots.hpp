// Plots of one episode as PNG, drawn by gnuplot: the joint angles of leader and follower,
// and θ2's reaction torque with the completion time t_f and the 1.2 N·m threshold marked;
// and its camera images.
#pragma once

#include <filesystem>
#include <vector>

#include "turner/dataset/episode.hpp"

namespace turner::cli {

// Returns the files written. Throws std::runtime_error when gnuplot is missing (install
// gnuplot-nox) or fails.
std::vector<std::filesystem::path> write_episode_plots(const dataset::Episode& episode,
                                                       const std::filesystem::path& folder);

}  // namespace turner::cli
