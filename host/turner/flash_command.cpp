#include "flash_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>

#include "device_session.hpp"
#include "turner/nn/model_blob.hpp"

namespace turner::cli {
namespace {

struct FlashOptions {
  link::LinkOptions link;
  std::string model;
  bool unchecked = false;
};

// Bytes done, bar, rate: redrawn in place on a terminal, every tenth of the way otherwise.
class TransferProgress {
 public:
  explicit TransferProgress(std::size_t total)
      : total_(total), start_(std::chrono::steady_clock::now()), terminal_(isatty(2) != 0) {}

  void update(std::size_t done) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t tenth = done * 10 / total_;
    if (!terminal_ && tenth == last_tenth_ && done != total_) return;
    last_tenth_ = tenth;
    const int width = 30;
    const int filled = static_cast<int>(static_cast<double>(done) / static_cast<double>(total_) * width);
    const double rate = elapsed > 0 ? static_cast<double>(done) / 1024.0 / elapsed : 0.0;
    fmt::print(stderr, "{}upload [{}{}] {:.1f}/{:.1f} KiB  {:.1f} KiB/s{}", terminal_ ? "\r" : "",
               std::string(filled, '#'), std::string(width - filled, ' '), static_cast<double>(done) / 1024.0,
               static_cast<double>(total_) / 1024.0, rate, terminal_ ? "   " : "\n");
    if (terminal_ && done == total_) fmt::print(stderr, "\n");
  }

 private:
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
  bool terminal_;
  std::size_t last_tenth_ = 0;
};

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), {}};
}

void run(const FlashOptions& o) {
  const std::vector<std::uint8_t> blob = read_file(o.model);
  if (blob.empty()) {
    throw std::invalid_argument(o.model +
                                " is empty (0 bytes), not a model blob: flash the file that 'turner train' or "
                                "'turner quantize' wrote");
  }
  std::uint32_t crc = 0;
  if (!o.unchecked) {
    const auto parsed = nn::parse_model_blob(blob);
    if (!parsed) {
      std::array<char, 256> text{};
      nn::blob::describe(parsed.error(), text);
      throw std::invalid_argument(o.model + ": " + text.data() + " ('turner model info' shows more)");
    }
    crc = parsed->crc;
  }
  DeviceSession s = open_session(o.link);
  fmt::print("flashing {} ({} bytes) to the {} device on {}\n", o.model, blob.size(),
             wire::device_kind_name(s.hello.kind), s.transport->name());
  TransferProgress progress(blob.size());
  const link::FlashReport r = s.client->flash(blob, [&](std::size_t done, std::size_t) { progress.update(done); });
  const double efficiency = 100.0 * static_cast<double>(r.payload_bytes) / static_cast<double>(r.wire_bytes_out);
  fmt::print("uploaded {} bytes in {:.2f} s ({:.1f} KiB/s), {} resends\n", r.payload_bytes, r.seconds,
             static_cast<double>(r.payload_bytes) / 1024.0 / r.seconds, r.resends);
  if (r.frames_out > 0) {
    fmt::print(
        "wire: {} CAN frames, {} data bytes host to device: upload efficiency {:.1f} % (payload / CAN data "
        "bytes); {} bytes back\n",
        r.frames_out, r.wire_bytes_out, efficiency, r.wire_bytes_in);
  } else {
    fmt::print("wire: {} bytes host to device: upload efficiency {:.1f} % (payload / wire bytes); {} bytes back\n",
               r.wire_bytes_out, efficiency, r.wire_bytes_in);
  }
  fmt::print("active model: {}\n", model_line(r.active));
  if (!o.unchecked && (r.active.crc != crc || !r.active.confirmed)) {
    throw std::runtime_error(
        fmt::format("the device reports model {:08x} active, not the one flashed ({:08x})", r.active.crc, crc));
  }
  fmt::print("confirmed: the flashed model (CRC-32 {:08x}) is active and passed its self-test on the device\n",
             r.active.crc);
}

}  // namespace

void add_flash_command(CLI::App& app) {
  auto o = std::make_shared<FlashOptions>();
  CLI::App* cmd =
      app.add_subcommand("flash", "Upload a model blob to a device: checked, committed and activated there");
  cmd->add_option("model", o->model, "model blob (turner quantize writes one)")->required()->check(CLI::ExistingFile);
  link::add_link_options(*cmd, o->link);
  cmd->add_flag("--unchecked", o->unchecked,
                "send the file even if it does not parse here (to see the device refuse it)");
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli
