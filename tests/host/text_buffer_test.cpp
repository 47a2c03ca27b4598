#include "turner/text/text_buffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

std::string str(const turner::text::TextSink& t) { return {t.view().data(), t.view().size()}; }

TEST(TextBuffer, FormatsIntegersHexAndFixedPoint) {
  turner::text::TextBuffer<128> t;
  t.append("a=").append_int(-42).append(" b=").append_uint(18446744073709551615ull).append(" h=");
  t.append_hex32(0xDEADBEEFu).append(" f=").append_fixed(-3.14159f, 3).append(" g=").append_fixed(0.0005f, 3);
  EXPECT_EQ(str(t), "a=-42 b=18446744073709551615 h=deadbeef f=-3.142 g=0.001");
  t.clear();
  t.append_int(INT64_MIN).append(" ").append_fixed(2.0f, 0);
  EXPECT_EQ(str(t), "-9223372036854775808 2");
}

TEST(TextBuffer, NonFiniteValuesAreNamed) {
  turner::text::TextBuffer<32> t;
  t.append_fixed(__builtin_nanf(""), 2).append(" ").append_fixed(-__builtin_inff(), 2);
  EXPECT_EQ(str(t), "nan -inf");
}

TEST(TextBuffer, OverflowTruncatesAndIsReported) {
  turner::text::TextBuffer<4> t;
  t.append("abcdef");
  EXPECT_EQ(str(t), "abcd");
  EXPECT_TRUE(t.truncated());
}

}  // namespace
