// An 8-bit RGB image, row-major with the first row at the top, and its PNG file form.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace turner::vision {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width · height · 3

  [[nodiscard]] const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
  [[nodiscard]] bool empty() const { return rgb.empty(); }
};

// Throws std::runtime_error naming the file and what went wrong.
void write_png(const Image& image, const std::filesystem::path& path);
Image read_png(const std::filesystem::path& path);

}  // namespace turner::vision
