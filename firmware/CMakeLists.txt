# The firmware application: modes, loop and command handling over the HAL interfaces.
add_library(turner_firmware INTERFACE)
target_include_directories(turner_firmware INTERFACE include)
target_link_libraries(turner_firmware INTERFACE turner_common turner_hal)

if(CMAKE_CROSSCOMPILING)
  turner_firmware_image(turner-firmware SOURCES src/main_mps2.cpp LIBRARIES turner_common)
  target_link_libraries(turner-firmware PRIVATE turner_firmware turner_hal_model)
  # The device: the application over UART0, for the host tool (tests/e2e).
  turner_firmware_image(turner-device-mps2 SOURCES src/device_mps2.cpp LIBRARIES turner_common)
  target_link_libraries(turner-device-mps2 PRIVATE turner_firmware turner_hal_model)
  # The device with the arms on two Dynamixel buses (UART1, UART2).
  turner_firmware_image(turner-device-dynamixel-mps2 SOURCES src/device_dynamixel_mps2.cpp
                        LIBRARIES turner_common turner_hal_dynamixel)
  target_link_libraries(turner-device-dynamixel-mps2 PRIVATE turner_firmware turner_hal_dynamixel)
  if(TURNER_TARGET_NAME STREQUAL "cortex-m7")
    target_compile_definitions(turner-device-mps2 PRIVATE TURNER_CORTEX_M7)
    target_compile_definitions(turner-device-dynamixel-mps2 PRIVATE TURNER_CORTEX_M7)
  endif()
endif()
