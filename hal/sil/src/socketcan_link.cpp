#include "turner/hal/sil/socketcan_link.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "turner/hal/can_link.hpp"
#include "turner/wire/protocol.hpp"

namespace turner::hal::sil {

SocketCanLink::SocketCanLink(const std::string& interface) {
  socket_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
  if (socket_ < 0) {
    if (errno == EAFNOSUPPORT) {
      throw std::runtime_error("cannot use CAN interface '" + interface +
                               "': this kernel has no SocketCAN (AF_CAN): load the can and can-raw modules "
                               "(modprobe can-raw), or use --pty; tests/socketcan boots a kernel that has them");
    }
    throw std::runtime_error("cannot open a CAN socket for '" + interface + "': " + std::strerror(errno) +
                             ": check that SocketCAN is usable here (modprobe can-raw), or use --pty");
  }
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) {
    close(socket_);
    throw std::runtime_error("no CAN interface '" + interface +
                             "': check 'ip link show'; a virtual one is made with "
                             "'ip link add dev " +
                             interface + " type vcan && ip link set up " + interface + "'");
  }
  // Only the host's packets: the device's own frames and other traffic stay out.
  const can_filter filter{wire::kCanHostToDeviceId, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
  setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = std::strerror(errno);
    close(socket_);
    throw std::runtime_error("cannot bind to CAN interface '" + interface + "': " + why);
  }
}

SocketCanLink::~SocketCanLink() {
  if (socket_ >= 0) close(socket_);
}

bool SocketCanLink::receive(wire::CanFrame& frame) {
  can_frame f{};
  if (::read(socket_, &f, sizeof f) != static_cast<ssize_t>(sizeof f)) return false;
  frame.id = f.can_id & CAN_SFF_MASK;
  frame.dlc = f.can_dlc;
  std::memcpy(frame.data.data(), f.data, 8);
  return true;
}

bool SocketCanLink::send(const wire::CanFrame& frame) {
  can_frame f{};
  f.can_id = frame.id;
  f.can_dlc = frame.dlc;
  std::memcpy(f.data, frame.data.data(), 8);
  return ::write(socket_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
}

static_assert(CanLink<SocketCanLink>);

}  // namespace turner::hal::sil
