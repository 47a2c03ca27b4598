// A fixed-capacity line builder for firmware and on-target test output: no printf (newlib's
// pulls in malloc), no allocation. Appends past the capacity are dropped and remembered.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::text {

class TextSink {
 public:
  TextSink(std::span<char> storage) : storage_(storage) {}  // NOLINT: a view over storage

  TextSink& append(const char* text);
  TextSink& append(std::span<const char> text);
  TextSink& append_char(char c);
  TextSink& append_uint(std::uint64_t value);
  TextSink& append_int(std::int64_t value);
  TextSink& append_hex32(std::uint32_t value);  // eight digits, no prefix
  // Fixed-point decimal rendering, rounded to `decimals` places; "nan" or "inf" when so.
  TextSink& append_fixed(float value, int decimals);

  [[nodiscard]] std::span<const char> view() const { return storage_.first(size_); }
  [[nodiscard]] bool truncated() const { return truncated_; }
  void clear() {
    size_ = 0;
    truncated_ = false;
  }

 private:
  std::span<char> storage_;
  std::size_t size_ = 0;
  bool truncated_ = false;
};

template <std::size_t Capacity>
class TextBuffer : public TextSink {
 public:
  TextBuffer() : TextSink(std::span<char>(storage_)) {}
  TextBuffer(const TextBuffer&) = delete;
  TextBuffer& operator=(const TextBuffer&) = delete;

 private:
  char storage_[Capacity];
};

}  // namespace turner::text
