# The Dynamixel Protocol 2.0 driver for the CRANE-X7's servos: common-grade code, built for
# the host and for the Cortex-M targets.
add_library(turner_hal_dynamixel STATIC src/control_table.cpp src/crc16.cpp src/emulated_servos.cpp src/packet.cpp src/servo_config.cpp)
target_include_directories(turner_hal_dynamixel PUBLIC include)
target_link_libraries(turner_hal_dynamixel PUBLIC turner_hal)
turner_embedded_code(turner_hal_dynamixel)
