// The joints of the two arms as the firmware sees them, whatever carries them (Dynamixel
// buses, the MuJoCo plant, a model): angles in, torques out, once per control period.
// Calls never block; they say whether they did the thing.
#pragma once

#include <concepts>
#include <cstdint>

#include "turner/robot/joints.hpp"
#include "turner/wire/joint_fault.hpp"

namespace turner::hal {

enum class Arm : std::uint8_t { leader, follower };

template <typename T>
concept JointBus = requires(T bus, Arm arm, const PerJoint<float>& torque, PerJoint<float>& angle) {
  // The latest angles of one arm [rad]; false when none arrived this period.
  { bus.read_angles(arm, angle) } -> std::same_as<bool>;
  // Motor torques [N·m], held until the next write; false when they could not be sent.
  { bus.write_torques(arm, torque) } -> std::same_as<bool>;
};

// A bus that can say which servo failed and how (the Dynamixel buses). The fault is the
// current one: silent and late clear when the servo answers again, errors the servo itself
// reported stay until cleared.
template <typename T>
concept ReportsJointFaults = requires(T bus, const T cbus) {
  { cbus.fault() } -> std::same_as<const wire::JointFault&>;
  bus.clear_fault();
};

// A bus whose cycle takes time that has to fit the period: its worst and mean cycle so far [µs].
template <typename T>
concept MeasuresBusCycle = requires(const T bus) {
  { bus.worst_cycle_us() } -> std::same_as<std::uint32_t>;
  { bus.mean_cycle_us() } -> std::same_as<std::uint32_t>;
};

}  // namespace turner::hal
