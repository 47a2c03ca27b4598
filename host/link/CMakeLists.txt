# The host's links to a device: serial (libserial), SocketCAN (raw and ISO-TP), the device
# protocol's client side and telemetry recording.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURNER_LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
add_library(turner_link STATIC
  src/can_transport.cpp
  src/device_client.cpp
  src/open_link.cpp
  src/serial_transport.cpp
  src/telemetry_recorder.cpp
)
target_include_directories(turner_link PUBLIC include)
target_link_libraries(turner_link PUBLIC turner_common turner_dataset CLI11::CLI11 PRIVATE turner_hal_sil PkgConfig::TURNER_LIBSERIAL)
turner_host_code(turner_link)
