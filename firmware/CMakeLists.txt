# The firmware application: modes, loop and command handling over the HAL interfaces.
add_library(turner_firmware INTERFACE)
target_include_directories(turner_firmware INTERFACE include)
target_link_libraries(turner_firmware INTERFACE turner_common turner_hal)

if(CMAKE_CROSSCOMPILING)
  turner_firmware_image(turner-firmware SOURCES src/main_mps2.cpp LIBRARIES turner_common)
  target_link_libraries(turner-firmware PRIVATE turner_firmware turner_hal_model)
endif()
