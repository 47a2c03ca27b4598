// The part of the X-series control table (Protocol 2.0) the arm's driver uses, the two servo
// models of the CRANE-X7, and the units the servos count in (DESIGN.md §3).
#pragma once

#include <cstdint>

namespace turner::hal::dynamixel {

namespace address {
inline constexpr std::uint16_t model_number = 0;            // 2 bytes
inline constexpr std::uint16_t return_delay_time = 9;       // 1 byte, 2 µs a unit
inline constexpr std::uint16_t operating_mode = 11;         // 1 byte
inline constexpr std::uint16_t current_limit = 38;          // 2 bytes
inline constexpr std::uint16_t torque_enable = 64;          // 1 byte
inline constexpr std::uint16_t hardware_error_status = 70;  // 1 byte
inline constexpr std::uint16_t bus_watchdog = 98;           // 1 byte, 20 ms a unit
inline constexpr std::uint16_t goal_current = 102;          // 2 bytes
inline constexpr std::uint16_t present_current = 126;       // 2 bytes
inline constexpr std::uint16_t present_velocity = 128;      // 4 bytes
inline constexpr std::uint16_t present_position = 132;      // 4 bytes
// One Sync Read takes current, velocity and position: 126…135.
inline constexpr std::uint16_t present_block = present_current;
inline constexpr std::uint16_t present_block_bytes = 10;
}  // namespace address

inline constexpr std::uint8_t kCurrentControlMode = 0;

// Hardware Error Status bits (their names: wire::hardware_error_text).
namespace hardware_error {
inline constexpr std::uint8_t input_voltage = 0x01;
inline constexpr std::uint8_t overheating = 0x04;
inline constexpr std::uint8_t motor_encoder = 0x08;
inline constexpr std::uint8_t electrical_shock = 0x10;
inline constexpr std::uint8_t overload = 0x20;
}  // namespace hardware_error

// The models, by the Model Number a Ping returns.
enum class ServoModel : std::uint16_t {
  xm430_w350 = 1020,
  xm540_w270 = 1120,
};
const char* servo_model_name(std::uint16_t model_number);

// The largest Current Limit each model accepts [units of 2.69 mA].
constexpr std::uint16_t max_current_limit(ServoModel m) { return m == ServoModel::xm540_w270 ? 2047 : 1193; }

// Units.
inline constexpr float kCurrentUnit_A = 0.00269f;
inline constexpr float kVelocityUnit_rad_s = 0.229f * 2.0f * 3.14159265f / 60.0f;
inline constexpr std::int32_t kCountsPerRev = 4096;
inline constexpr std::int32_t kCenterCount = 2048;  // the joint's zero
inline constexpr float kRadPerCount = 2.0f * 3.14159265f / static_cast<float>(kCountsPerRev);

}  // namespace turner::hal::dynamixel
