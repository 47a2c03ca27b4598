// A value or an error, without exceptions: the return type of every fallible call in
// common/ and firmware/. std::expected is C++23; this is the subset the project uses.
#pragma once

#include <new>
#include <type_traits>
#include <utility>

namespace turner {

template <typename E>
struct Unexpected {
  E error;
};

template <typename E>
Unexpected(E) -> Unexpected<E>;

template <typename T, typename E>
class [[nodiscard]] Expected {
  static_assert(std::is_trivially_destructible_v<E>, "errors are plain values");

 public:
  Expected(T value) : has_value_(true), value_(std::move(value)) {}  // NOLINT: implicit by design
  Expected(Unexpected<E> u) : has_value_(false), error_(u.error) {}  // NOLINT: implicit by design

  Expected(const Expected& other) : has_value_(other.has_value_) {
    if (has_value_) {
      new (&value_) T(other.value_);
    } else {
      error_ = other.error_;
    }
  }
  Expected& operator=(const Expected&) = delete;
  ~Expected() {
    if (has_value_) value_.~T();
  }

  [[nodiscard]] bool has_value() const { return has_value_; }
  explicit operator bool() const { return has_value_; }

  // Preconditions: has_value() for value(), !has_value() for error().
  T& value() { return value_; }
  const T& value() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  [[nodiscard]] E error() const { return error_; }

 private:
  bool has_value_;
  union {
    T value_;
    E error_;
  };
};

}  // namespace turner
