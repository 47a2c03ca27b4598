// One episode, one HDF5 file (readable with h5py; layout in docs/dataset.md):
//   attributes of /      format "turner-episode", format_version, id, source, object, mass_kg,
//                        seed, rate_hz, command_x_m, command_y_m, command_T_s, success,
//                        completion_time_s
//   /leader/{theta,omega,tau}, /follower/{theta,omega,tau}   float32 [samples, 8], rad, rad/s, N·m
//   /images/start, /images/end                                uint8 [480, 640, 3], RGB, top row first
//   /truth (attributes x_m, y_m, object_tray_contact_s, object_on_tray, turner_tray_contact_s)   simulation only
// Files carry no timestamps, so the same episode always gives the same bytes.
#pragma once

#include <filesystem>

#include "turner/dataset/episode.hpp"

namespace turner::dataset {

inline constexpr int kEpisodeFormatVersion = 1;

// Written to a temporary file next to path and renamed into place: a file at path is always
// complete. Throws std::runtime_error naming the file.
void write_episode(const Episode& episode, const std::filesystem::path& path);

// Throws std::runtime_error naming the file and the field that is missing or malformed.
Episode read_episode(const std::filesystem::path& path);

}  // namespace turner::dataset
