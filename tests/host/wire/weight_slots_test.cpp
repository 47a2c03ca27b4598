// Power loss during an upload and its commit, at every storage write, as MCUboot's simulator
// interrupts an update at every flash operation: the write is cut off half done (half the
// bytes of a program, half a sector of an erase), nothing after it happens, and the device
// boots again on what the flash holds.
#include <gtest/gtest.h>

#include "device_rig.hpp"
#include "test_blobs.hpp"

namespace turner::testing {
namespace {

class PowerCutFlash {
 public:
  PowerCutFlash(std::span<std::uint8_t> memory, std::size_t writes_until_cut)
      : flash_(memory, kSectorBytes), memory_(memory), left_(writes_until_cut) {}

  [[nodiscard]] std::size_t sector_bytes() const { return flash_.sector_bytes(); }
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return flash_.bytes(); }

  bool erase_sector(std::size_t sector) {
    if (!allowed()) {
      if (just_cut_) std::memset(memory_.data() + sector * kSectorBytes, 0xFF, kSectorBytes / 2);
      return false;
    }
    return flash_.erase_sector(sector);
  }

  bool program(std::size_t offset, std::span<const std::uint8_t> data) {
    if (!allowed()) {
      if (just_cut_) flash_.program(offset, data.first(data.size() / 2 & ~std::size_t{3}));
      return false;
    }
    return flash_.program(offset, data);
  }

  [[nodiscard]] std::size_t writes() const { return writes_; }
  [[nodiscard]] bool cut() const { return cut_; }

 private:
  bool allowed() {
    just_cut_ = false;
    if (cut_) return false;
    if (left_ == 0) {
      cut_ = just_cut_ = true;
      return false;
    }
    --left_;
    ++writes_;
    return true;
  }

  hal::RamFlash flash_;
  std::span<std::uint8_t> memory_;
  std::size_t left_;
  std::size_t writes_ = 0;
  bool cut_ = false;
  bool just_cut_ = false;
};
static_assert(hal::NvStorage<PowerCutFlash>);

TEST(WeightSlots, APowerLossAtEveryWriteLeavesAValidModelActive) {
  const std::vector<std::uint8_t> old_model = int8_model(1, 8, 1);
  const std::vector<std::uint8_t> new_model = int8_model(2, 32, 2);
  const std::uint32_t old_crc = nn::parse_model_blob(old_model)->crc;
  const std::uint32_t new_crc = nn::parse_model_blob(new_model)->crc;

  // The flash with the old model confirmed, and how many writes a whole update takes.
  Flash installed;
  {
    hal::RamFlash flash(installed.bytes, kSectorBytes);
    DeviceRig rig(flash);
    ASSERT_FALSE(rig.flash(old_model));
  }
  std::size_t total_writes = 0;
  {
    Flash copy = installed;
    PowerCutFlash flash(copy.bytes, SIZE_MAX);
    DeviceRig<PowerCutFlash> rig(flash);
    ASSERT_FALSE(rig.flash(new_model));
    total_writes = flash.writes();
  }
  ASSERT_GT(total_writes, 6u);

  std::size_t booted_old = 0, booted_new = 0;
  for (std::size_t cut_at = 0; cut_at <= total_writes; ++cut_at) {
    Flash copy = installed;
    {
      PowerCutFlash flash(copy.bytes, cut_at);
      DeviceRig<PowerCutFlash> rig(flash);
      rig.flash(new_model);
      EXPECT_EQ(flash.cut(), cut_at < total_writes);
    }
    hal::RamFlash after(copy.bytes, kSectorBytes);
    DeviceRig rebooted(after);
    const wire::ModelIdentity& id = rebooted.store.identity();
    ASSERT_TRUE(id.present && id.confirmed) << "no valid model after a power loss at write " << cut_at;
    ASSERT_TRUE(id.crc == old_crc || id.crc == new_crc) << "write " << cut_at;
    (id.crc == new_crc ? booted_new : booted_old)++;
    // The active model is whole: it parses and passes its self-test on the engine.
    EXPECT_TRUE(nn::run_self_test(rebooted.engine, rebooted.store.view()).passed) << "write " << cut_at;
  }
  EXPECT_GT(booted_old, 0u);
  EXPECT_GT(booted_new, 0u);
  std::printf("power cut at each of %zu writes: %zu boots on the old model, %zu on the new\n", total_writes + 1,
              booted_old, booted_new);
}

TEST(WeightSlots, ACandidateThatFailsProbationIsRejectedAndThePreviousModelRestored) {
  const std::vector<std::uint8_t> good = int8_model(1, 8, 3);
  Flash f;
  hal::RamFlash flash(f.bytes, kSectorBytes);
  {
    DeviceRig rig(flash);
    ASSERT_FALSE(rig.flash(good));
  }
  // A committed but unconfirmed slot whose self-test fails, as if written by a device whose
  // check was skipped: sealed directly.
  const std::vector<std::uint8_t> bad = with_wrong_self_test(int8_model(1, 8, 4), 1, 8);
  firmware::WeightSlots<hal::RamFlash> slots(flash, kSlotBytes);
  ASSERT_FALSE(slots.begin(static_cast<std::uint32_t>(bad.size()), wire::upload_crc(bad), 0));
  ASSERT_FALSE(slots.write(0, bad));
  ASSERT_FALSE(slots.complete());
  ASSERT_FALSE(slots.seal(99));
  ASSERT_TRUE(slots.choose().candidate);

  DeviceRig rebooted(flash);
  EXPECT_EQ(rebooted.store.identity().crc, nn::parse_model_blob(good)->crc);
  EXPECT_EQ(rebooted.store.rollbacks(), 1u);
  EXPECT_TRUE(slots.record(1).rejected);
  DeviceRig again(flash);
  EXPECT_EQ(again.store.rollbacks(), 0u) << "a rejected slot is not tried again";
}

TEST(RamFlash, KeepsTheFlashRules) {
  alignas(4) std::array<std::uint8_t, 2 * kSectorBytes> m{};
  hal::RamFlash flash(m, kSectorBytes);
  const std::uint8_t ones[4] = {0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_FALSE(flash.program(0, ones)) << "bits cannot be set without an erase";
  ASSERT_TRUE(flash.erase_sector(0));
  EXPECT_TRUE(flash.program(0, ones));
  const std::uint8_t some[4] = {0x0F, 0xF0, 0x00, 0xFF};
  EXPECT_TRUE(flash.program(4, some));
  EXPECT_FALSE(flash.program(2, some)) << "misaligned";
  EXPECT_FALSE(flash.erase_sector(2));
  EXPECT_FALSE(flash.program(2 * kSectorBytes - 2, some)) << "past the end";
}

}  // namespace
}  // namespace turner::testing
