#include "turner/hal/dynamixel/control_table.hpp"

namespace turner::hal::dynamixel {

const char* servo_model_name(std::uint16_t model_number) {
  switch (static_cast<ServoModel>(model_number)) {
    case ServoModel::xm430_w350: return "XM430-W350";
    case ServoModel::xm540_w270: return "XM540-W270";
  }
  return "an unknown model";
}

}  // namespace turner::hal::dynamixel
