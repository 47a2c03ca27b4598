// Flash for the SIL device: a file mapped into memory, so that the models survive a restart
// (or plain memory when no file is named), with the flash rules of RamFlash on top
// (nv_storage.hpp). A new file starts erased.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "turner/hal/ram_flash.hpp"

namespace turner::hal::sil {

class FileFlash {
 public:
  // An empty path: memory only. Throws std::runtime_error naming the file.
  FileFlash(const std::string& path, std::size_t bytes, std::size_t sector_bytes);
  ~FileFlash();
  FileFlash(const FileFlash&) = delete;
  FileFlash& operator=(const FileFlash&) = delete;

  [[nodiscard]] std::size_t sector_bytes() const { return flash_.sector_bytes(); }
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return flash_.bytes(); }
  bool erase_sector(std::size_t sector) { return flash_.erase_sector(sector); }
  bool program(std::size_t offset, std::span<const std::uint8_t> data) { return flash_.program(offset, data); }

 private:
  static std::span<std::uint8_t> map(const std::string& path, std::size_t bytes);

  std::span<std::uint8_t> memory_;
  RamFlash flash_;
};

}  // namespace turner::hal::sil
