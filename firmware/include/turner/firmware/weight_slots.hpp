// Two model slots in non-volatile storage, written as MCUboot writes images: an upload goes
// to the slot that is not running, and its trailer, at the slot's end, is written last.
//
//   slot k          [k·slot_bytes, (k+1)·slot_bytes): the blob, then the 32-byte trailer
//   trailer         length, CRC-32, generation (one write), then each marker word alone:
//                   commit (the image is complete and checked), confirmed (it passed its
//                   self-test on this device), rejected (it failed it)
//
// The trailer's CRC is the CRC-32 of the whole image (not the one upload_begin announces), so
// that a slot is checked without parsing it. A slot is valid when committed, not rejected, and
// its bytes still match that CRC; the active model is the newest confirmed valid slot, and a
// newer committed one that is not yet confirmed is the candidate for probation. The trailer's
// sector is erased first when an upload starts, so a slot being written is never taken for a
// committed one; image sectors are erased as the upload reaches them. Every write is one
// storage call, and a power loss between any two of them (or during one) leaves the previous
// valid slot as it was.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/codec/crc32.hpp"
#include "turner/hal/nv_storage.hpp"
#include "turner/wire/byte_io.hpp"
#include "turner/wire/device_error.hpp"
#include "turner/wire/messages.hpp"

namespace turner::firmware {

inline constexpr std::size_t kSlotCount = 2;
inline constexpr std::size_t kTrailerBytes = 32;

struct SlotRecord {
  bool committed = false;
  bool confirmed = false;
  bool rejected = false;
  bool intact = false;  // the bytes match the CRC
  std::uint32_t length = 0;
  std::uint32_t crc = 0;
  std::uint32_t generation = 0;
  [[nodiscard]] bool valid() const { return committed && !rejected && intact; }
};

struct SlotChoice {
  std::optional<std::size_t> active;     // newest confirmed valid slot
  std::optional<std::size_t> candidate;  // newer committed, unconfirmed: to be tried
};

template <hal::NvStorage Storage>
class WeightSlots {
 public:
  // slot_bytes: a multiple of the sector size; the storage holds kSlotCount slots.
  WeightSlots(Storage& storage, std::size_t slot_bytes) : storage_(storage), slot_bytes_(slot_bytes) {}

  [[nodiscard]] std::size_t capacity() const { return slot_bytes_ - kTrailerBytes; }

  [[nodiscard]] std::span<const std::uint8_t> image(std::size_t slot, std::size_t length) const {
    return storage_.bytes().subspan(slot * slot_bytes_, length);
  }

  // verify: check the bytes against the CRC (one pass over the image).
  [[nodiscard]] SlotRecord record(std::size_t slot, bool verify = true) const {
    wire::ByteReader r(storage_.bytes().subspan(trailer_offset(slot), kTrailerBytes));
    SlotRecord s;
    s.length = r.u32();
    s.crc = r.u32();
    s.generation = r.u32();
    s.committed = r.u32() == kCommitted;
    s.confirmed = r.u32() == kConfirmed;
    s.rejected = r.u32() == kRejected;
    s.intact = s.committed && s.length <= capacity() && (!verify || codec::crc32(image(slot, s.length)) == s.crc);
    return s;
  }

  [[nodiscard]] SlotChoice choose() const {
    SlotChoice c;
    SlotRecord records[kSlotCount];
    for (std::size_t k = 0; k < kSlotCount; ++k) records[k] = record(k);
    for (std::size_t k = 0; k < kSlotCount; ++k) {
      if (records[k].valid() && records[k].confirmed &&
          (!c.active || records[k].generation > records[*c.active].generation)) {
        c.active = k;
      }
    }
    for (std::size_t k = 0; k < kSlotCount; ++k) {
      const bool newer = !c.active || records[k].generation > records[*c.active].generation;
      if (records[k].valid() && !records[k].confirmed && newer &&
          (!c.candidate || records[k].generation > records[*c.candidate].generation)) {
        c.candidate = k;
      }
    }
    return c;
  }

  // Starts writing an image of size bytes into the slot that is not `running`; crc is the one
  // upload_begin announces (wire::upload_crc of the image).
  std::optional<wire::DeviceError> begin(std::uint32_t size, std::uint32_t crc, std::optional<std::size_t> running) {
    if (size == 0 || size > capacity()) {
      return wire::DeviceError{wire::ErrorCode::upload_too_large, size, static_cast<std::uint32_t>(capacity())};
    }
    open_ = false;
    target_ = running ? (*running + 1) % kSlotCount : 0;
    const std::size_t sectors = slot_bytes_ / storage_.sector_bytes();
    const std::size_t first = target_ * sectors;
    if (!storage_.erase_sector(first + sectors - 1)) return storage_error(trailer_offset(target_));
    erased_ = 0;
    size_ = size;
    crc_ = crc;
    received_ = 0;
    running_crc_ = codec::Crc32{};
    body_crc_ = 0;
    open_ = true;
    return std::nullopt;
  }

  std::optional<wire::DeviceError> write(std::uint32_t offset, std::span<const std::uint8_t> bytes) {
    if (!open_) return wire::DeviceError{wire::ErrorCode::no_upload};
    if (offset != received_) return wire::DeviceError{wire::ErrorCode::chunk_out_of_order, offset, received_};
    const std::uint64_t end = static_cast<std::uint64_t>(offset) + bytes.size();
    if (end > size_)
      return wire::DeviceError{wire::ErrorCode::chunk_beyond_end, static_cast<std::uint32_t>(end), size_};
    const std::size_t sector_bytes = storage_.sector_bytes();
    const std::size_t sectors = slot_bytes_ / sector_bytes;
    const std::size_t base = target_ * slot_bytes_;
    // The trailer's sector was erased at begin; the ones before it are erased on first use.
    while (erased_ < sectors - 1 && erased_ * sector_bytes < end) {
      if (!storage_.erase_sector(target_ * sectors + erased_)) return storage_error(base + erased_ * sector_bytes);
      ++erased_;
    }
    if (!storage_.program(base + offset, bytes)) return storage_error(base + offset);
    // The CRC announced covers the bytes before the blob's own CRC; the trailer's, all of them.
    const std::size_t body_end = size_ > wire::kBlobCrcBytes ? size_ - wire::kBlobCrcBytes : 0;
    const std::size_t in_body = offset < body_end ? std::min<std::size_t>(bytes.size(), body_end - offset) : 0;
    running_crc_.update(bytes.first(in_body));
    if (in_body > 0 && offset + in_body == body_end) body_crc_ = running_crc_.value();
    running_crc_.update(bytes.subspan(in_body));
    received_ = static_cast<std::uint32_t>(end);
    return std::nullopt;
  }

  // The whole upload arrived and is the model announced: the bytes to check before seal().
  // Its last kBlobCrcBytes are left to the blob's parser, which compares them with the same CRC.
  [[nodiscard]] std::optional<wire::DeviceError> complete() const {
    if (!open_) return wire::DeviceError{wire::ErrorCode::no_upload};
    if (received_ != size_) return wire::DeviceError{wire::ErrorCode::upload_incomplete, received_, size_};
    if (body_crc_ != crc_) return wire::DeviceError{wire::ErrorCode::transfer_crc, body_crc_, crc_};
    return std::nullopt;
  }
  [[nodiscard]] std::span<const std::uint8_t> uploaded() const { return image(target_, size_); }
  [[nodiscard]] std::size_t target() const { return target_; }
  [[nodiscard]] std::uint32_t received() const { return open_ ? received_ : 0; }
  void abandon() { open_ = false; }

  // Writes the trailer, commit marker last: the upload becomes the candidate.
  std::optional<wire::DeviceError> seal(std::uint32_t generation) {
    std::uint8_t head[12];
    wire::ByteWriter(head).u32(size_).u32(running_crc_.value()).u32(generation);
    open_ = false;
    const std::size_t at = trailer_offset(target_);
    if (!storage_.program(at, head)) return storage_error(at);
    return mark(target_, kCommitOffset, kCommitted);
  }

  std::optional<wire::DeviceError> confirm(std::size_t slot) { return mark(slot, kConfirmOffset, kConfirmed); }
  std::optional<wire::DeviceError> reject(std::size_t slot) { return mark(slot, kRejectOffset, kRejected); }

 private:
  static constexpr std::uint32_t kCommitted = 0x544D4F43u;  // "COMT"
  static constexpr std::uint32_t kConfirmed = 0x4B4F4B4Fu;  // "OKOK"
  static constexpr std::uint32_t kRejected = 0x4A434552u;   // "REJC"
  static constexpr std::size_t kCommitOffset = 12;
  static constexpr std::size_t kConfirmOffset = 16;
  static constexpr std::size_t kRejectOffset = 20;

  [[nodiscard]] std::size_t trailer_offset(std::size_t slot) const { return (slot + 1) * slot_bytes_ - kTrailerBytes; }

  static wire::DeviceError storage_error(std::size_t offset) {
    return wire::DeviceError{wire::ErrorCode::storage_failed, static_cast<std::uint32_t>(offset)};
  }

  std::optional<wire::DeviceError> mark(std::size_t slot, std::size_t field, std::uint32_t value) {
    std::uint8_t word[4];
    wire::ByteWriter(word).u32(value);
    const std::size_t at = trailer_offset(slot) + field;
    if (!storage_.program(at, word)) return storage_error(at);
    return std::nullopt;
  }

  Storage& storage_;
  std::size_t slot_bytes_;
  std::size_t target_ = 0;
  std::size_t erased_ = 0;
  std::uint32_t size_ = 0;
  std::uint32_t crc_ = 0;
  std::uint32_t received_ = 0;
  codec::Crc32 running_crc_{};  // of every byte received
  std::uint32_t body_crc_ = 0;  // of those before the blob's own CRC, once they are all in
  bool open_ = false;
};

}  // namespace turner::firmware
