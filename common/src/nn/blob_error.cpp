#include "turner/nn/blob_error.hpp"

#include "turner/text/text_buffer.hpp"

namespace turner::nn::blob {
namespace {

bool shown_in_hex(Field f) { return f == Field::magic || f == Field::crc; }

const char* advice(Field f) {
  switch (f) {
    case Field::header:
    case Field::total_bytes:
    case Field::crc: return "the blob is truncated or corrupt: copy it again or export it again";
    case Field::alignment: return "place the blob at a 4-byte aligned address";
    case Field::magic: return "this is not a turner model blob";
    case Field::version:
    case Field::scheme: return "export the model again with this build's `turner quantize`";
    case Field::layers:
    case Field::units: return "train a model within this build's capacity (1-8 layers of 4-256 units, multiples of 4)";
    case Field::inputs:
    case Field::outputs:
    case Field::fed_back_outputs: return "the blob is not an S2SM model of this system (24 inputs, 42 outputs)";
    default: return "the exporter wrote an invalid value: export the model again";
  }
}

void number(text::TextSink& s, Field f, std::int64_t v) {
  if (shown_in_hex(f)) {
    s.append("0x").append_hex32(static_cast<std::uint32_t>(v));
  } else {
    s.append_int(v);
  }
}

void refusal(text::TextSink& s, const Error& e) {
  s.append("model blob refused: ").append(field_name(e.field));
  if (e.layer != 0) s.append(" of layer ").append_uint(e.layer);
  const bool per_element = e.problem == Problem::not_finite || e.problem == Problem::empty_range ||
                           (e.problem == Problem::out_of_range && e.field != Field::layers && e.field != Field::units &&
                            e.field != Field::cell_frac_bits && e.field != Field::input_headroom);
  if (per_element) s.append(" at element ").append_uint(e.index);
  s.append(" ");
  switch (e.problem) {
    case Problem::truncated:
      s.append("needs ").append_int(e.expected).append(" bytes, the blob has ").append_int(e.found);
      break;
    case Problem::misaligned: s.append("is not 4-byte aligned"); break;
    case Problem::wrong_value:
      s.append("is ");
      number(s, e.field, e.found);
      s.append(", expected ");
      number(s, e.field, e.expected);
      break;
    case Problem::unsupported:
      s.append("is ").append_int(e.found).append(", which this build does not read");
      if (e.expected != 0) s.append(" (it reads ").append_int(e.expected).append(")");
      break;
    case Problem::beyond_capacity:
      s.append("is ").append_int(e.found).append(", beyond the capacity of ").append_int(e.expected);
      break;
    case Problem::not_multiple:
      s.append("is ").append_int(e.found).append(", not a multiple of ").append_int(e.expected);
      break;
    case Problem::not_finite: s.append("is not a finite number"); break;
    case Problem::empty_range: s.append("has its minimum not below its maximum"); break;
    case Problem::out_of_range:
      s.append("is ").append_int(e.found).append(", outside ").append_int(e.lower).append("..").append_int(e.expected);
      break;
    case Problem::size_mismatch: break;  // declared_size() words it
  }
  s.append("; ").append(advice(e.field));
}

// The header's word first: it is what was meant, the bytes are what arrived.
void declared_size(text::TextSink& s, const Error& e) {
  s.append("model blob refused: the header declares a ").append(field_name(e.field)).append(" of ");
  s.append_int(e.found).append(" bytes but the file holds ").append_int(e.expected).append(" (");
  if (e.found > e.expected) {
    s.append("truncated");
  } else {
    s.append_int(e.expected - e.found).append(" bytes more than the blob");
  }
  s.append(": copy it again or export it again)");
}

}  // namespace

const char* field_name(Field f) {
  switch (f) {
    case Field::header: return "header";
    case Field::alignment: return "blob address";
    case Field::magic: return "magic";
    case Field::version: return "format version";
    case Field::total_bytes: return "total size";
    case Field::crc: return "CRC-32";
    case Field::scheme: return "quantisation scheme";
    case Field::layers: return "layer count";
    case Field::units: return "units per layer";
    case Field::inputs: return "input count";
    case Field::outputs: return "output count";
    case Field::fed_back_outputs: return "fed-back output count";
    case Field::input_headroom: return "input headroom";
    case Field::test_steps: return "self-test step count";
    case Field::test_tolerance: return "self-test tolerance";
    case Field::normalisation: return "normalisation";
    case Field::cell_frac_bits: return "cell-state fraction bits";
    case Field::gate_bias: return "gate bias";
    case Field::row_multiplier: return "row multiplier";
    case Field::row_shift: return "row shift";
    case Field::gate_weights: return "gate weights";
    case Field::output_scale: return "output scale";
    case Field::output_bias: return "output bias";
    case Field::output_weights: return "output weights";
    case Field::test_inputs: return "self-test inputs";
    case Field::test_outputs: return "self-test outputs";
  }
  return "unknown field";
}

std::size_t describe(const Error& e, std::span<char> out) {
  if (out.empty()) return 0;
  text::TextSink s(out.first(out.size() - 1));
  if (e.problem == Problem::size_mismatch) {
    declared_size(s, e);
  } else {
    refusal(s, e);
  }
  const std::size_t n = s.view().size();
  out[n] = '\0';
  return n;
}

}  // namespace turner::nn::blob
