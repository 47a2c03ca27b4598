# Hardware interfaces (include/) and their backends.
add_library(turner_hal INTERFACE)
target_include_directories(turner_hal INTERFACE include)
target_link_libraries(turner_hal INTERFACE turner_common)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(cortex_m)
else()
  add_library(turner_hal_host STATIC host/src/console.cpp)
  target_link_libraries(turner_hal_host PUBLIC turner_hal)
  turner_host_code(turner_hal_host)
  # The SIL device's backends: its link on a pseudo-terminal or SocketCAN, the host clock,
  # flash in a file, serial ports for Dynamixel buses.
  # A serial port through libserial for the Dynamixel buses (U2D2 adapters).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TURNER_HAL_LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
  add_library(turner_hal_sil STATIC sil/src/file_flash.cpp sil/src/pty_link.cpp sil/src/serial_port_link.cpp
                                    sil/src/socketcan_link.cpp)
  target_include_directories(turner_hal_sil PUBLIC sil/include)
  target_link_libraries(turner_hal_sil PUBLIC turner_hal PRIVATE PkgConfig::TURNER_HAL_LIBSERIAL)
  turner_host_code(turner_hal_sil)
endif()

add_subdirectory(dynamixel)

add_library(turner_hal_model INTERFACE)
target_include_directories(turner_hal_model INTERFACE model/include)
target_link_libraries(turner_hal_model INTERFACE turner_hal)
