#include "turner/text/text_buffer.hpp"

#include "turner/math/scalar.hpp"

namespace turner::text {

TextSink& TextSink::append_char(char c) {
  if (size_ < storage_.size()) {
    storage_[size_++] = c;
  } else {
    truncated_ = true;
  }
  return *this;
}

TextSink& TextSink::append(const char* text) {
  while (*text != '\0') append_char(*text++);
  return *this;
}

TextSink& TextSink::append(std::span<const char> text) {
  for (const char c : text) append_char(c);
  return *this;
}

TextSink& TextSink::append_uint(std::uint64_t value) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) append_char(digits[--n]);
  return *this;
}

TextSink& TextSink::append_int(std::int64_t value) {
  if (value < 0) {
    append_char('-');
    return append_uint(static_cast<std::uint64_t>(-(value + 1)) + 1);
  }
  return append_uint(static_cast<std::uint64_t>(value));
}

TextSink& TextSink::append_hex32(std::uint32_t value) {
  constexpr char kDigits[] = "0123456789abcdef";
  for (int shift = 28; shift >= 0; shift -= 4) append_char(kDigits[(value >> shift) & 0xFu]);
  return *this;
}

TextSink& TextSink::append_fixed(float value, int decimals) {
  if (value != value) return append("nan");
  if (!math::is_finite(value)) return append(value > 0.0f ? "inf" : "-inf");
  if (value < 0.0f) {
    append_char('-');
    value = -value;
  }
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  // Beyond 2^63 the integer part cannot be rendered exactly; such values are not printed here.
  const float scaled = value * static_cast<float>(scale) + 0.5f;
  if (!(scaled < 9.2e18f)) return append("big");
  const auto units = static_cast<std::uint64_t>(scaled);
  append_uint(units / scale);
  if (decimals > 0) {
    append_char('.');
    std::uint64_t fraction = units % scale;
    for (std::uint64_t div = scale / 10; div > 0; div /= 10) {
      append_char(static_cast<char>('0' + fraction / div));
      fraction %= div;
    }
  }
  return *this;
}

}  // namespace turner::text
