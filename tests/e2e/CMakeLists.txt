# End-to-end runs of the host tool against devices over real links.
if(TURNER_CORTEX_M)
  add_test(NAME serial_link_end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serial_link_test.sh $<TARGET_FILE:turner> $<TARGET_FILE:turner-device>
                   ${TURNER_TARGET_DIR_cortex-m4f}/images/turner-device-mps2.elf)
  # Timing-sensitive (500 Hz streaming, QEMU in real time): not alongside other tests.
  set_tests_properties(serial_link_end_to_end PROPERTIES LABELS e2e TIMEOUT 180 RUN_SERIAL ON)
  add_test(NAME dynamixel_bus_end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dynamixel_bus_test.sh $<TARGET_FILE:turner> $<TARGET_FILE:turner-device>
                   ${TURNER_TARGET_DIR_cortex-m4f}/images/turner-device-dynamixel-mps2.elf)
  # Real time (the host device's 2 ms loop against the emulator process): not alongside other tests.
  set_tests_properties(dynamixel_bus_end_to_end PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL ON)
endif()
# The protocol client written from docs/protocol.md alone, against the SIL device on a pty.
find_package(Python3 3.8 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME protocol_client_end_to_end
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/protocol_client_test.py $<TARGET_FILE:turner>
                   $<TARGET_FILE:turner-device> ${PROJECT_SOURCE_DIR}/tools/protocol_client.py)
  # 500 Hz telemetry is checked sample by sample: not alongside other tests.
  set_tests_properties(protocol_client_end_to_end PROPERTIES LABELS e2e TIMEOUT 60 RUN_SERIAL ON)
else()
  message(WARNING "no python3: protocol_client_end_to_end is not built (./run installs python3)")
endif()
