#include "turner/codec/crc32.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

namespace {

std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Crc32, CheckValueOfTheStandard) { EXPECT_EQ(turner::codec::crc32(bytes("123456789")), 0xCBF43926u); }

TEST(Crc32, EmptyInputIsZero) { EXPECT_EQ(turner::codec::crc32({}), 0u); }

TEST(Crc32, IncrementalEqualsOneShot) {
  turner::codec::Crc32 crc;
  crc.update(bytes("1234"));
  crc.update(bytes("56789"));
  EXPECT_EQ(crc.value(), 0xCBF43926u);
}

TEST(Crc32, WordsAreLittleEndian) {
  turner::codec::Crc32 a;
  a.update_u32(0x34333231u);  // "1234"
  EXPECT_EQ(a.value(), turner::codec::crc32(bytes("1234")));
}

}  // namespace
