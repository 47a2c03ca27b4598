#include "turner/link/can_transport.hpp"

#include <linux/can.h>
#include <linux/can/isotp.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace turner::link {

namespace {

[[noreturn]] void no_can(const std::string& what) { throw std::runtime_error(what); }

}  // namespace

CanTransport::CanTransport(const std::string& interface) : interface_(interface) {
  raw_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
  if (raw_ < 0) {
    if (errno == EAFNOSUPPORT) {
      no_can("cannot use CAN interface '" + interface +
             "': this kernel has no SocketCAN (AF_CAN): load the can, can-raw and can-isotp modules (modprobe can-raw "
             "can-isotp), or use --serial PATH; ctest's socketcan_vm boots a kernel that has them");
    }
    no_can("cannot open a CAN socket for '" + interface + "': " + std::strerror(errno) +
           ": check that SocketCAN is usable here (modprobe can-raw), or use --serial PATH");
  }
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) {
    close(raw_);
    no_can("no CAN interface '" + interface + "': check 'ip link show'; a virtual one is made with 'ip link add dev " +
           interface + " type vcan && ip link set up " + interface + "'");
  }
  ifreq request{};
  std::strncpy(request.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (ioctl(raw_, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP) == 0) {
    close(raw_);
    no_can("CAN interface '" + interface + "' is down: 'ip link set up " + interface + "'");
  }
  const std::array<can_filter, 2> filters = {
      can_filter{wire::kCanTelemetryBaseId, CAN_SFF_MASK & ~(wire::kCanTelemetryIds - 1)},
      can_filter{wire::kCanHostToDeviceId & ~3u, CAN_SFF_MASK & ~3u},
  };
  setsockopt(raw_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(), sizeof filters);
  // While a write waits for an upload packet to go out, nothing reads this socket: it must
  // hold every frame of the packet (2 KiB is 294 frames) or the wire count comes out short.
  const int buffer_bytes = 4 << 20;
  if (setsockopt(raw_, SOL_SOCKET, SO_RCVBUFFORCE, &buffer_bytes, sizeof buffer_bytes) != 0) {
    setsockopt(raw_, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(raw_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = std::strerror(errno);
    close(raw_);
    no_can("cannot bind to CAN interface '" + interface + "': " + why);
  }

  isotp_ = ::socket(PF_CAN, SOCK_DGRAM, CAN_ISOTP);
  if (isotp_ < 0) {
    close(raw_);
    no_can("this kernel has SocketCAN but no ISO-TP: 'modprobe can-isotp' (Linux 5.10 or newer)");
  }
  // Each write returns once the whole packet is on the bus, so a missing flow control from
  // the device is reported by that write.
  can_isotp_options options{};
  options.flags = CAN_ISOTP_WAIT_TX_DONE;
  setsockopt(isotp_, SOL_CAN_ISOTP, CAN_ISOTP_OPTS, &options, sizeof options);
  sockaddr_can tp{};
  tp.can_family = AF_CAN;
  tp.can_ifindex = static_cast<int>(index);
  tp.can_addr.tp.tx_id = wire::kCanHostToDeviceId;
  tp.can_addr.tp.rx_id = wire::kCanDeviceToHostId;
  if (bind(isotp_, reinterpret_cast<const sockaddr*>(&tp), sizeof tp) != 0) {
    const std::string why = std::strerror(errno);
    close(raw_);
    close(isotp_);
    no_can("cannot bind ISO-TP on '" + interface + "': " + why);
  }
}

CanTransport::~CanTransport() {
  if (isotp_ >= 0) close(isotp_);
  if (raw_ >= 0) close(raw_);
}

std::uint32_t CanTransport::incomplete_samples() const { return assembler_.incomplete(); }

void CanTransport::send(std::span<const std::uint8_t> packet) {
  const ssize_t n = ::send(isotp_, packet.data(), packet.size(), 0);
  if (n != static_cast<ssize_t>(packet.size())) {
    const int e = errno;
    if (e == ECOMM || e == ETIMEDOUT) {
      throw std::runtime_error("no ISO-TP flow control from the device on " + interface_ +
                               ": is turner-device (or the board) running on this interface?");
    }
    if (e == ENETDOWN)
      throw std::runtime_error("CAN interface '" + interface_ + "' is down: 'ip link set up " + interface_ + "'");
    throw std::runtime_error("sending on " + interface_ + " failed: " + std::strerror(e));
  }
  counters_.packet_bytes_out += packet.size();
}

void CanTransport::drain_raw() {
  can_frame f{};
  while (::read(raw_, &f, sizeof f) == static_cast<ssize_t>(sizeof f)) {
    const std::uint32_t id = f.can_id & CAN_SFF_MASK;
    if (id == wire::kCanHostToDeviceId) {
      ++counters_.frames_out;
      counters_.wire_bytes_out += f.can_dlc;
      continue;
    }
    ++counters_.frames_in;
    counters_.wire_bytes_in += f.can_dlc;
    if (id == wire::kCanDeviceToHostId) continue;
    wire::CanFrame frame;
    frame.id = id;
    frame.dlc = f.can_dlc;
    std::memcpy(frame.data.data(), f.data, 8);
    if (const auto s = assembler_.on_frame(frame)) deliver(*s);
  }
}

std::optional<std::vector<std::uint8_t>> CanTransport::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<std::uint8_t> buffer(8192);
  for (;;) {
    drain_raw();
    const ssize_t n = ::recv(isotp_, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n > 0) {
      buffer.resize(static_cast<std::size_t>(n));
      drain_raw();
      return buffer;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      ++counters_.bad_frames_in;  // a broken ISO-TP transfer from the device
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) return std::nullopt;
    std::array<pollfd, 2> p = {pollfd{raw_, POLLIN, 0}, pollfd{isotp_, POLLIN, 0}};
    poll(p.data(), p.size(), static_cast<int>(left.count()) + 1);
  }
}

}  // namespace turner::link
