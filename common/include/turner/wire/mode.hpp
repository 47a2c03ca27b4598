// The device's operating modes and why it is in SAFE, as both ends name them.
//   idle        both arms hold their pose: the follower by eq. (4) towards it, the leader by
//               position control (eq. 5 with the DOB); the only mode in which a model is
//               activated
//   teleop      four-channel bilateral control of the pair, eqs. (3)–(4), recorded
//   autonomous  the S2SM model's leader prediction drives the follower through eq. (4); the
//               leader arm is held
//   safe        both arms gravity compensated and damped, latched until an explicit idle
#pragma once

#include <cstdint>

namespace turner::wire {

enum class Mode : std::uint8_t { idle = 0, teleop = 1, autonomous = 2, safe = 3 };

enum class SafeReason : std::uint8_t {
  none = 0,
  commanded = 1,      // the host asked for it
  link_lost = 2,      // no packet from the host within the timeout in autonomous
  model_output = 3,   // a non-finite or out-of-range model output
  joint_limit = 4,    // a joint beyond its velocity or angle limit, or a non-finite value
  torque_limit = 5,   // a torque held at its limit for too long
  overruns = 6,       // control ticks repeatedly missed their deadline
  joints_silent = 7,  // the joint bus stopped answering
  servo_fault = 8,    // a servo reported a hardware or instruction error (Status::joint_fault)
};

const char* mode_name(Mode m);
const char* safe_reason_text(SafeReason r);

}  // namespace turner::wire
