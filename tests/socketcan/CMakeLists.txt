# Real SocketCAN inside a QEMU-booted Debian kernel (this machine's kernel has no AF_CAN).
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
set(turner_commands ${PROJECT_SOURCE_DIR}/host/turner)
add_executable(turner-vm-tool vm_tool_main.cpp
  ${turner_commands}/device_session.cpp ${turner_commands}/flash_command.cpp ${turner_commands}/logs_command.cpp
  ${turner_commands}/mode_command.cpp ${turner_commands}/status_command.cpp)
target_include_directories(turner-vm-tool PRIVATE ${turner_commands})
target_link_libraries(turner-vm-tool PRIVATE turner_link turner_firmware CLI11::CLI11 fmt::fmt)
turner_host_code(turner-vm-tool)

add_test(NAME socketcan_vm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_vm.sh $<TARGET_FILE:turner> $<TARGET_FILE:turner-vm-tool>
                 $<TARGET_FILE:turner-device> ${CMAKE_BINARY_DIR}/socketcan-cache)
set_tests_properties(socketcan_vm PROPERTIES LABELS e2e TIMEOUT 300 RUN_SERIAL ON SKIP_RETURN_CODE 77)
