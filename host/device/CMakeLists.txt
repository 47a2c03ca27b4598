# The SIL device: the firmware application as a host process.
add_executable(turner-device main.cpp)
target_link_libraries(turner-device PRIVATE turner_cpu_level turner_firmware turner_hal_sil turner_hal_model turner_hal_dynamixel turner_sil CLI11::CLI11 fmt::fmt)
turner_host_code(turner-device)
