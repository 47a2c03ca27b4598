// The device's model: the weight slots, the inference engine bound to the active slot, and
// the checks between them (MCUboot's flow with the blob's own test vector as the self-test).
//   commit    the upload is checked in place — CRC, blob format and version, dimensions
//             within the engine's capacity, the self-test re-run on this device's engine —
//             then sealed; the new slot is then tried on probation at once
//   probation bind, self-test, then confirm; on failure the slot is rejected and the
//             previous model is bound again
//   boot      the newest confirmed slot is bound; a newer unconfirmed one (a commit whose
//             confirmation a power loss cut off) is tried on probation first
// Only the caller knows whether the arms are idle: it commits in idle only.
#pragma once

#include <cstring>
#include <optional>

#include "turner/firmware/weight_slots.hpp"
#include "turner/nn/lstm_engine.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn/self_test.hpp"
#include "turner/wire/messages.hpp"

namespace turner::firmware {

template <typename E>
concept BindableEngine = nn::LstmEngine<E> && requires(E engine, const nn::ModelView& model) {
  { engine.bind(model) } -> std::same_as<std::optional<nn::BindError>>;
};

template <hal::NvStorage Storage, BindableEngine Engine>
class ModelStore {
 public:
  // capacity: the largest model the device takes (the engine may hold other shapes of the
  // same state size; the device promises this one).
  ModelStore(Storage& storage, std::size_t slot_bytes, Engine& engine, const nn::ModelDims& capacity)
      : slots_(storage, slot_bytes), engine_(engine), capacity_(capacity) {}

  void boot() {
    const SlotChoice choice = slots_.choose();
    active_slot_ = choice.active;
    if (choice.candidate) probation(*choice.candidate);
    bind_active();
  }

  std::optional<wire::DeviceError> begin(std::uint32_t size, std::uint32_t crc) {
    return slots_.begin(size, crc, active_slot_);
  }
  std::optional<wire::DeviceError> write(std::uint32_t offset, std::span<const std::uint8_t> bytes) {
    return slots_.write(offset, bytes);
  }

  std::optional<wire::DeviceError> commit() {
    if (const auto e = slots_.complete()) {
      slots_.abandon();
      return e;
    }
    nn::ModelView view{};
    float error = 0.0f;
    if (const auto e = check(slots_.uploaded(), view, error)) {
      slots_.abandon();
      bind_active();
      return e;
    }
    const std::size_t target = slots_.target();
    if (const auto e = slots_.seal(next_generation())) {
      bind_active();
      return e;
    }
    return probation(target);
  }

  [[nodiscard]] bool has_model() const { return identity_.present && identity_.confirmed; }
  [[nodiscard]] const wire::ModelIdentity& identity() const { return identity_; }
  [[nodiscard]] const nn::ModelView& view() const { return view_; }
  [[nodiscard]] std::size_t capacity() const { return slots_.capacity(); }
  [[nodiscard]] std::uint32_t received() const { return slots_.received(); }
  [[nodiscard]] std::uint32_t rollbacks() const { return rollbacks_; }
  [[nodiscard]] const WeightSlots<Storage>& slots() const { return slots_; }

 private:
  // Leaves the engine bound to the blob when it passes.
  std::optional<wire::DeviceError> check(std::span<const std::uint8_t> bytes, nn::ModelView& view, float& error) {
    auto parsed = nn::parse_model_blob(bytes);
    if (!parsed) {
      wire::DeviceError e{wire::ErrorCode::blob_refused};
      e.blob = parsed.error();
      return e;
    }
    view = *parsed;
    const bool fits = view.dims.layers <= capacity_.layers && view.dims.units <= capacity_.units;
    if (!fits || engine_.bind(view))
      return wire::DeviceError{wire::ErrorCode::wrong_shape, view.dims.layers, view.dims.units};
    const nn::SelfTestResult t = nn::run_self_test(engine_, view);
    error = t.max_error;
    if (!t.passed)
      return wire::DeviceError{wire::ErrorCode::self_test_failed, bits(t.max_error), bits(view.test.tolerance)};
    return std::nullopt;
  }

  std::optional<wire::DeviceError> probation(std::size_t slot) {
    // The parser checks the blob's own CRC, so the slot's need not be checked again here.
    const SlotRecord r = slots_.record(slot, false);
    nn::ModelView view{};
    float error = 0.0f;
    if (const auto e = check(slots_.image(slot, r.length), view, error)) {
      ++rollbacks_;
      slots_.reject(slot);
      bind_active();
      return e;
    }
    if (const auto e = slots_.confirm(slot)) {
      bind_active();
      return e;
    }
    // The engine is bound to the slot by the check that just passed.
    activate(slot, view, error);
    return std::nullopt;
  }

  void bind_active() {
    identity_ = wire::ModelIdentity{};
    if (!active_slot_) return;
    const SlotRecord r = slots_.record(*active_slot_);
    nn::ModelView view{};
    float error = 0.0f;
    if (!r.valid() || check(slots_.image(*active_slot_, r.length), view, error)) {
      active_slot_.reset();
      return;
    }
    activate(*active_slot_, view, error);
  }

  void activate(std::size_t slot, const nn::ModelView& view, float self_test_error) {
    const SlotRecord r = slots_.record(slot, false);
    active_slot_ = slot;
    view_ = view;
    identity_.present = true;
    identity_.confirmed = r.confirmed;
    identity_.slot = static_cast<std::uint8_t>(slot);
    identity_.generation = r.generation;
    identity_.crc = view.crc;
    identity_.bytes = view.total_bytes;
    identity_.layers = static_cast<std::uint16_t>(view.dims.layers);
    identity_.units = static_cast<std::uint16_t>(view.dims.units);
    identity_.self_test_error = self_test_error;
  }

  [[nodiscard]] std::uint32_t next_generation() const {
    std::uint32_t newest = 0;
    for (std::size_t k = 0; k < kSlotCount; ++k) {
      const SlotRecord r = slots_.record(k, false);
      if (r.committed && r.generation > newest) newest = r.generation;
    }
    return newest + 1;
  }

  static std::uint32_t bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
  }

  WeightSlots<Storage> slots_;
  Engine& engine_;
  nn::ModelDims capacity_;
  std::optional<std::size_t> active_slot_;
  nn::ModelView view_{};
  wire::ModelIdentity identity_{};
  std::uint32_t rollbacks_ = 0;
};

}  // namespace turner::firmware
