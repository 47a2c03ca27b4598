// Why a model blob was refused: the field, what is wrong with it, and the numbers involved,
// as a value (no exceptions) and as a sentence for the operator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::nn::blob {

enum class Field : std::uint8_t {
  header,
  alignment,
  magic,
  version,
  total_bytes,
  crc,
  scheme,
  layers,
  units,
  inputs,
  outputs,
  fed_back_outputs,
  input_headroom,
  test_steps,
  test_tolerance,
  normalisation,
  cell_frac_bits,
  gate_bias,
  row_multiplier,
  row_shift,
  gate_weights,
  output_scale,
  output_bias,
  output_weights,
  test_inputs,
  test_outputs,
};

enum class Problem : std::uint8_t {
  truncated,        // fewer bytes than the field needs
  misaligned,       // not at a 4-byte boundary in memory
  wrong_value,      // found ≠ expected
  unsupported,      // a value this build does not know
  beyond_capacity,  // found > expected (the capacity)
  not_multiple,     // found is not a multiple of expected
  not_finite,
  empty_range,    // min ≥ max
  out_of_range,   // found outside [expected_min, expected]
  size_mismatch,  // the header declares found bytes, the blob holds expected
};

struct Error {
  Field field;
  Problem problem;
  std::uint32_t layer = 0;  // 1-based for per-layer fields, 0 otherwise
  std::uint32_t index = 0;  // element within the field
  std::int64_t found = 0;
  std::int64_t expected = 0;  // or the upper bound
  std::int64_t lower = 0;     // lower bound for out_of_range
};

const char* field_name(Field f);

// "model blob refused: <field> <what is wrong> (<numbers>); <what to do>" (for a size
// mismatch: "the header declares ... but the file holds ... (<what to do>)"), NUL-terminated
// and truncated to fit; returns the characters written, without the NUL.
std::size_t describe(const Error& error, std::span<char> out);

}  // namespace turner::nn::blob
