#include "turner/wire/mode.hpp"

namespace turner::wire {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::idle: return "idle";
    case Mode::teleop: return "teleop";
    case Mode::autonomous: return "autonomous";
    case Mode::safe: return "safe";
  }
  return "unknown";
}

const char* safe_reason_text(SafeReason r) {
  switch (r) {
    case SafeReason::none: return "none";
    case SafeReason::commanded: return "commanded by the host";
    case SafeReason::link_lost: return "link to the host lost in autonomous mode";
    case SafeReason::model_output: return "the model gave a non-finite or out-of-range output";
    case SafeReason::joint_limit: return "a joint passed its velocity or angle limit";
    case SafeReason::torque_limit: return "a joint torque stayed at its limit";
    case SafeReason::overruns: return "control ticks repeatedly missed their deadline";
    case SafeReason::joints_silent: return "the joints stopped answering";
    case SafeReason::servo_fault: return "a servo reported an error";
  }
  return "unknown";
}

}  // namespace turner::wire
