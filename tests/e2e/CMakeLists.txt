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
