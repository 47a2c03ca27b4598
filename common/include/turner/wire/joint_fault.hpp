// A servo that failed, as the device reports it in its status: which arm, which joint and
// servo, what happened, and the servo's own error bits. Joint buses that can tell one servo
// from another (the Dynamixel buses) fill it in; the SIL and model buses never fault.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::wire {

enum class JointFaultKind : std::uint8_t {
  none = 0,
  silent = 1,             // no answer within the period
  late = 2,               // an answer that came after the period it was due in
  hardware_error = 3,     // the servo's alert bit; code = its Hardware Error Status bits
  instruction_error = 4,  // the servo refused an instruction; code = the status error byte
  bad_reply = 5,          // replies with bad CRC, stuffing or length; code = how many
  wrong_model = 6,        // a Ping found another model than the joint needs; code = model / 10
  setup_refused = 7,      // the servo did not take its setup (mode, limits, watchdog)
};

struct JointFault {
  JointFaultKind kind = JointFaultKind::none;
  std::uint8_t arm = 0;       // 0 leader, 1 follower
  std::uint8_t joint = 0;     // θ1…θ8 as 1…8; 0 when no joint is known
  std::uint8_t servo_id = 0;  // the servo's bus ID
  std::uint8_t code = 0;
};

const char* joint_fault_kind_text(JointFaultKind k);
// Hardware Error Status bits (X series): 0x01 input voltage, 0x04 overheating, 0x08 motor
// encoder, 0x10 electrical shock, 0x20 overload.
const char* hardware_error_text(std::uint8_t bits);
// "follower θ2 (servo 3): hardware error (overload): ..." with what to do.
std::size_t describe(const JointFault& f, std::span<char> out);

}  // namespace turner::wire
