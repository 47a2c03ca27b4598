#include "turner/wire/joint_fault.hpp"

#include "turner/text/text_buffer.hpp"

namespace turner::wire {

const char* joint_fault_kind_text(JointFaultKind k) {
  switch (k) {
    case JointFaultKind::none: return "none";
    case JointFaultKind::silent: return "stopped answering";
    case JointFaultKind::late: return "answers too late for the 2 ms period";
    case JointFaultKind::hardware_error: return "hardware error";
    case JointFaultKind::instruction_error: return "refused an instruction";
    case JointFaultKind::bad_reply: return "garbled replies";
    case JointFaultKind::wrong_model: return "is not the servo model this joint needs";
    case JointFaultKind::setup_refused: return "did not take its setup";
  }
  return "unknown fault";
}

const char* hardware_error_text(std::uint8_t bits) {
  // The most serious first: after an electrical shock or an encoder fault the servo cannot be
  // trusted at all; overheating and overload are what a blocked arm produces.
  if ((bits & 0x10u) != 0) return "electrical shock";
  if ((bits & 0x08u) != 0) return "motor encoder error";
  if ((bits & 0x04u) != 0) return "overheating";
  if ((bits & 0x20u) != 0) return "overload";
  if ((bits & 0x01u) != 0) return "input voltage out of range";
  return bits == 0 ? "not read yet" : "unknown hardware error";
}

std::size_t describe(const JointFault& f, std::span<char> out) {
  if (out.empty()) return 0;
  text::TextSink t(out.first(out.size() - 1));
  if (f.kind == JointFaultKind::none) {
    t.append("no joint fault");
  } else {
    t.append(f.arm == 0 ? "leader" : "follower");
    if (f.joint != 0) t.append(" joint ").append_uint(f.joint);
    t.append(" (servo ID ").append_uint(f.servo_id).append("): ").append(joint_fault_kind_text(f.kind));
    switch (f.kind) {
      case JointFaultKind::silent: t.append("; check its cable, power and ID, then send 'turner mode idle'"); break;
      case JointFaultKind::late:
        t.append("; set its Return Delay Time to 0 and the adapter's latency timer to 1 ms");
        break;
      case JointFaultKind::hardware_error:
        t.append(" (").append(hardware_error_text(f.code)).append(", bits 0x").append_hex32(f.code);
        t.append("); the servo has shut its torque off: remove the cause, power-cycle or reboot it");
        break;
      case JointFaultKind::instruction_error: t.append(" (error byte ").append_uint(f.code).append(")"); break;
      case JointFaultKind::bad_reply:
        t.append(" (").append_uint(f.code).append(" bad packets); check the bus wiring and termination");
        break;
      case JointFaultKind::wrong_model:
        t.append(" (model number ").append_uint(static_cast<std::uint32_t>(f.code) * 10u).append("); check the IDs");
        break;
      case JointFaultKind::setup_refused:
        t.append(" (error byte ").append_uint(f.code).append("); check its firmware and EEPROM lock");
        break;
      case JointFaultKind::none: break;
    }
  }
  const std::span<const char> v = t.view();
  out[v.size()] = '\0';
  return v.size();
}

}  // namespace turner::wire
