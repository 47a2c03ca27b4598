#include "turner/nn/model_blob.hpp"

#include <bit>
#include <optional>

#include "turner/codec/crc32.hpp"
#include "turner/math/scalar.hpp"
#include "turner/nn/fixed_point.hpp"

namespace turner::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "model blobs are read in place as little-endian");

using blob::Error;
using blob::Field;
using blob::Problem;

template <typename T>
T read(std::span<const std::uint8_t> bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

template <typename T>
PackedArray<T> array_at(std::span<const std::uint8_t> bytes, std::size_t offset, std::size_t count) {
  return PackedArray<T>(bytes.data() + offset, count);
}

Unexpected<Error> refuse(Field field, Problem problem, std::int64_t found = 0, std::int64_t expected = 0,
                         std::uint32_t layer = 0, std::uint32_t index = 0, std::int64_t lower = 0) {
  return Unexpected<Error>{Error{field, problem, layer, index, found, expected, lower}};
}

// Index of the first non-finite element, or size() when all are finite.
std::size_t first_non_finite(const PackedArray<float>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!math::is_finite(a[i])) return i;
  }
  return a.size();
}

struct Check {
  Field field;
  PackedArray<float> values;
  std::uint32_t layer;
};

bool all_finite(const Check& check, Error& error) {
  const std::size_t at = first_non_finite(check.values);
  if (at == check.values.size()) return true;
  error = Error{check.field, Problem::not_finite, check.layer, static_cast<std::uint32_t>(at), 0, 0, 0};
  return false;
}

Expected<ModelDims, Error> read_dims(std::span<const std::uint8_t> bytes) {
  const ModelDims dims{read<std::uint32_t>(bytes, blob::header::kLayers),
                       read<std::uint32_t>(bytes, blob::header::kUnits)};
  if (dims.layers < 1 || dims.layers > kMaxLayers) {
    return refuse(Field::layers, Problem::out_of_range, dims.layers, kMaxLayers, 0, 0, 1);
  }
  if (dims.units < kUnitMultiple || dims.units > kMaxUnits) {
    return refuse(Field::units, Problem::out_of_range, dims.units, kMaxUnits, 0, 0, kUnitMultiple);
  }
  if (dims.units % kUnitMultiple != 0) return refuse(Field::units, Problem::not_multiple, dims.units, kUnitMultiple);
  const std::uint32_t inputs = read<std::uint32_t>(bytes, blob::header::kInputs);
  if (inputs != kInputs) return refuse(Field::inputs, Problem::wrong_value, inputs, kInputs);
  const std::uint32_t outputs = read<std::uint32_t>(bytes, blob::header::kOutputs);
  if (outputs != kOutputs) return refuse(Field::outputs, Problem::wrong_value, outputs, kOutputs);
  const std::uint32_t fed_back = read<std::uint32_t>(bytes, blob::header::kFedBackOutputs);
  if (fed_back != kFedBackOutputs)
    return refuse(Field::fed_back_outputs, Problem::wrong_value, fed_back, kFedBackOutputs);
  return dims;
}

std::optional<Error> check_normalisation(const Normalisation& n) {
  Error error{};
  for (const PackedArray<float>* a : {&n.input_min, &n.input_max, &n.output_min, &n.output_max}) {
    if (!all_finite({Field::normalisation, *a, 0}, error)) return error;
  }
  for (std::size_t i = 0; i < kInputs; ++i) {
    if (!(n.input_min[i] < n.input_max[i])) {
      return Error{Field::normalisation, Problem::empty_range, 0, static_cast<std::uint32_t>(i), 0, 0, 0};
    }
  }
  for (std::size_t i = 0; i < kOutputs; ++i) {
    if (!(n.output_min[i] < n.output_max[i])) {
      return Error{Field::normalisation, Problem::empty_range, 0, static_cast<std::uint32_t>(kInputs + i), 0, 0, 0};
    }
  }
  return std::nullopt;
}

std::optional<Error> check_multipliers(const PackedArray<std::int32_t>& multiplier,
                                       const PackedArray<std::uint8_t>& shift, std::uint32_t number) {
  for (std::size_t r = 0; r < multiplier.size(); ++r) {
    const std::int32_t m = multiplier[r];
    if (m < 0) {
      return Error{
          Field::row_multiplier, Problem::out_of_range, number, static_cast<std::uint32_t>(r), m, 0x7FFFFFFF, 0};
    }
    const std::uint8_t s = shift[r];
    if (s < fixed::kMinShift || s > fixed::kMaxShift) {
      return Error{Field::row_shift, Problem::out_of_range, number, static_cast<std::uint32_t>(r), s,
                   fixed::kMaxShift, fixed::kMinShift};
    }
  }
  return std::nullopt;
}

std::optional<Error> check_int8_layer(const LayerView& layer, std::uint32_t number) {
  if (layer.cell_frac_bits < fixed::kMinCellFracBits || layer.cell_frac_bits > fixed::kMaxCellFracBits) {
    return Error{Field::cell_frac_bits,   Problem::out_of_range,  number, 0, layer.cell_frac_bits,
                 fixed::kMaxCellFracBits, fixed::kMinCellFracBits};
  }
  for (std::size_t r = 0; r < layer.bias_q12.size(); ++r) {
    const std::int32_t bias = layer.bias_q12[r];
    if (bias < -fixed::kMaxBiasQ12 || bias > fixed::kMaxBiasQ12) {
      return Error{Field::gate_bias,   Problem::out_of_range, number, static_cast<std::uint32_t>(r), bias,
                   fixed::kMaxBiasQ12, -fixed::kMaxBiasQ12};
    }
  }
  if (const auto e = check_multipliers(layer.multiplier_x, layer.shift_x, number)) return e;
  return check_multipliers(layer.multiplier_h, layer.shift_h, number);
}

// −128 would break the no-overflow bound of the int8 kernels (model_dims.hpp).
std::optional<Error> check_symmetric(Field field, const std::int8_t* weights, std::size_t count, std::uint32_t layer) {
  for (std::size_t i = 0; i < count; ++i) {
    if (weights[i] < -fixed::kWeightMax) {
      return Error{field,
                   Problem::out_of_range,
                   layer,
                   static_cast<std::uint32_t>(i),
                   weights[i],
                   fixed::kWeightMax,
                   -fixed::kWeightMax};
    }
  }
  return std::nullopt;
}

}  // namespace

Expected<ModelView, Error> parse_model_blob(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < blob::header::kSize) {
    return refuse(Field::header, Problem::truncated, static_cast<std::uint32_t>(bytes.size()),
                  static_cast<std::uint32_t>(blob::header::kSize));
  }
  if (reinterpret_cast<std::uintptr_t>(bytes.data()) % 4 != 0) return refuse(Field::alignment, Problem::misaligned);
  const std::uint32_t magic = read<std::uint32_t>(bytes, blob::header::kMagic);
  if (magic != blob::kMagic) return refuse(Field::magic, Problem::wrong_value, magic, blob::kMagic);
  const std::uint32_t version = read<std::uint32_t>(bytes, blob::header::kVersion);
  if (version != blob::kFormatVersion)
    return refuse(Field::version, Problem::unsupported, version, blob::kFormatVersion);
  const std::uint32_t total = read<std::uint32_t>(bytes, blob::header::kTotalBytes);
  if (total != bytes.size()) {
    return refuse(Field::total_bytes, Problem::size_mismatch, total, static_cast<std::uint32_t>(bytes.size()));
  }
  if (total % 4 != 0) return refuse(Field::total_bytes, Problem::not_multiple, total, 4);
  const std::uint32_t stored_crc = read<std::uint32_t>(bytes, total - 4);
  const std::uint32_t crc = codec::crc32(bytes.first(total - 4));
  if (crc != stored_crc) return refuse(Field::crc, Problem::wrong_value, stored_crc, crc);

  ModelView view{};
  view.total_bytes = total;
  view.crc = crc;
  const std::uint32_t scheme = read<std::uint32_t>(bytes, blob::header::kScheme);
  if (scheme != static_cast<std::uint32_t>(blob::Scheme::float32) &&
      scheme != static_cast<std::uint32_t>(blob::Scheme::int8_rows)) {
    return refuse(Field::scheme, Problem::unsupported, scheme);
  }
  view.scheme = static_cast<blob::Scheme>(scheme);
  const bool int8 = view.scheme == blob::Scheme::int8_rows;
  const auto dims = read_dims(bytes);
  if (!dims) return Unexpected<Error>{dims.error()};
  view.dims = *dims;
  view.input_headroom_log2 = read<std::uint32_t>(bytes, blob::header::kInputHeadroomLog2);
  constexpr std::uint32_t kMaxHeadroomLog2 = 4;
  if (view.input_headroom_log2 > (int8 ? kMaxHeadroomLog2 : 0u)) {
    return refuse(Field::input_headroom, Problem::out_of_range, view.input_headroom_log2, int8 ? kMaxHeadroomLog2 : 0u);
  }
  view.test.steps = read<std::uint32_t>(bytes, blob::header::kTestSteps);
  if (view.test.steps > blob::kMaxTestSteps) {
    return refuse(Field::test_steps, Problem::beyond_capacity, view.test.steps, blob::kMaxTestSteps);
  }
  view.test.tolerance = read<float>(bytes, blob::header::kTestTolerance);
  if (!math::is_finite(view.test.tolerance) || view.test.tolerance < 0.0f) {
    return refuse(Field::test_tolerance, Problem::not_finite);
  }

  const blob::Layout at = blob::layout(view.dims, view.scheme, view.test.steps);
  if (at.total != total) {
    return refuse(Field::total_bytes, Problem::wrong_value, total, static_cast<std::uint32_t>(at.total));
  }

  view.provenance.dataset_hash = read<std::uint64_t>(bytes, blob::header::kDatasetHash);
  view.provenance.seed = read<std::uint64_t>(bytes, blob::header::kSeed);
  view.provenance.epochs = read<std::uint32_t>(bytes, blob::header::kEpochs);
  view.provenance.validation_loss = read<float>(bytes, blob::header::kValidationLoss);
  std::memcpy(view.provenance.source.data(), bytes.data() + blob::header::kSource, blob::kSourceChars);
  view.provenance.source[blob::kSourceChars] = '\0';

  view.normalisation = {array_at<float>(bytes, at.input_min, kInputs), array_at<float>(bytes, at.input_max, kInputs),
                        array_at<float>(bytes, at.output_min, kOutputs),
                        array_at<float>(bytes, at.output_max, kOutputs)};
  if (const auto error = check_normalisation(view.normalisation)) return Unexpected<Error>{*error};

  Error error{};
  const std::size_t rows = view.dims.gate_rows();
  for (std::size_t k = 0; k < view.dims.layers; ++k) {
    const blob::LayerLayout& l = at.layers[k];
    LayerView& layer = view.layers[k];
    const auto number = static_cast<std::uint32_t>(k + 1);
    if (int8) {
      layer.cell_frac_bits = read<std::uint32_t>(bytes, l.cell_frac_bits);
      layer.bias_q12 = array_at<std::int32_t>(bytes, l.bias, rows);
      layer.multiplier_x = array_at<std::int32_t>(bytes, l.multiplier_x, rows);
      layer.shift_x = array_at<std::uint8_t>(bytes, l.shift_x, rows);
      layer.multiplier_h = array_at<std::int32_t>(bytes, l.multiplier_h, rows);
      layer.shift_h = array_at<std::uint8_t>(bytes, l.shift_h, rows);
      layer.weights_q = reinterpret_cast<const std::int8_t*>(bytes.data() + l.weights);
      if (const auto e = check_int8_layer(layer, number)) return Unexpected<Error>{*e};
      if (const auto e = check_symmetric(Field::gate_weights, layer.weights_q, view.dims.layer_weights(k), number)) {
        return Unexpected<Error>{*e};
      }
    } else {
      layer.bias = array_at<float>(bytes, l.bias, rows);
      layer.weights = array_at<float>(bytes, l.weights, view.dims.layer_weights(k));
      if (!all_finite({Field::gate_bias, layer.bias, number}, error) ||
          !all_finite({Field::gate_weights, layer.weights, number}, error)) {
        return Unexpected<Error>{error};
      }
    }
  }

  view.output.bias = array_at<float>(bytes, at.output_bias, kOutputs);
  if (!all_finite({Field::output_bias, view.output.bias, 0}, error)) return Unexpected<Error>{error};
  if (int8) {
    view.output.scale = array_at<float>(bytes, at.output_scale, kOutputs);
    if (!all_finite({Field::output_scale, view.output.scale, 0}, error)) return Unexpected<Error>{error};
    view.output.weights_q = reinterpret_cast<const std::int8_t*>(bytes.data() + at.output_weights);
    if (const auto e = check_symmetric(Field::output_weights, view.output.weights_q, view.dims.output_weights(), 0)) {
      return Unexpected<Error>{*e};
    }
  } else {
    view.output.weights = array_at<float>(bytes, at.output_weights, view.dims.output_weights());
    if (!all_finite({Field::output_weights, view.output.weights, 0}, error)) return Unexpected<Error>{error};
  }

  view.test.inputs = array_at<float>(bytes, at.test_inputs, kInputs * view.test.steps);
  view.test.outputs = array_at<float>(bytes, at.test_outputs, kOutputs * view.test.steps);
  if (!all_finite({Field::test_inputs, view.test.inputs, 0}, error) ||
      !all_finite({Field::test_outputs, view.test.outputs, 0}, error)) {
    return Unexpected<Error>{error};
  }
  return view;
}

}  // namespace turner::nn
