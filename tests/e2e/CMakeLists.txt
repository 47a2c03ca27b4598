# End-to-end runs of the host tool against devices over real links.
if(TURNER_CORTEX_M)
  add_test(NAME serial_link_end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serial_link_test.sh $<TARGET_FILE:turner> $<TARGET_FILE:turner-device>
                   ${TURNER_TARGET_DIR_cortex-m4f}/images/turner-device-mps2.elf)
  # Timing-sensitive (500 Hz streaming, QEMU in real time): not alongside other tests.
  set_tests_properties(serial_link_end_to_end PROPERTIES LABELS "host;e2e" TIMEOUT 180 RUN_SERIAL ON)
endif()
