# Programs that run on the host and on each Cortex-M under QEMU and must print the same.
if(CMAKE_CROSSCOMPILING)
  turner_firmware_image(controller-vectors SOURCES controller_vectors.cpp LIBRARIES turner_common)
  turner_firmware_image(nn-vectors SOURCES nn_vectors.cpp LIBRARIES turner_common)
  turner_firmware_image(dynamixel-vectors SOURCES dynamixel_vectors.cpp LIBRARIES turner_common turner_hal_dynamixel)
  target_link_libraries(dynamixel-vectors PRIVATE turner_hal_dynamixel)
  # Deliberately not a turner_firmware_image: it exists to be refused by the image check.
  add_executable(heap-canary heap_canary.cpp $<TARGET_OBJECTS:turner_hal_cortex_m>)
  set_target_properties(heap-canary PROPERTIES SUFFIX ".elf")
  target_link_libraries(heap-canary PRIVATE turner_hal_cortex_m)
  target_link_options(heap-canary PRIVATE -T${TURNER_LINKER_SCRIPT})
else()
  add_executable(controller-vectors controller_vectors.cpp)
  target_link_libraries(controller-vectors PRIVATE turner_common turner_hal_host)
  turner_embedded_code(controller-vectors)
  add_executable(nn-vectors nn_vectors.cpp)
  target_link_libraries(nn-vectors PRIVATE turner_common turner_hal_host)
  turner_embedded_code(nn-vectors)
  add_executable(dynamixel-vectors dynamixel_vectors.cpp)
  target_link_libraries(dynamixel-vectors PRIVATE turner_common turner_hal_dynamixel turner_hal_host)
  turner_embedded_code(dynamixel-vectors)
  if(TURNER_CORTEX_M)
    turner_target_test(controller_vectors controller-vectors EXPECT_FROM controller-vectors)
    turner_target_test(nn_vectors nn-vectors EXPECT_FROM nn-vectors)
    turner_target_test(dynamixel_vectors dynamixel-vectors EXPECT_FROM dynamixel-vectors)
    turner_target_test(firmware_teleop turner-firmware)
    add_test(NAME firmware_image_check_refuses_heap
             COMMAND ${CMAKE_COMMAND} -DELF=${TURNER_TARGET_DIR_cortex-m4f}/images/heap-canary.elf
                     -DNM=arm-none-eabi-nm -DSIZE=arm-none-eabi-size -DTARGET_NAME=cortex-m4f
                     -P ${PROJECT_SOURCE_DIR}/cmake/check_image.cmake)
    set_tests_properties(firmware_image_check_refuses_heap PROPERTIES
                         PASS_REGULAR_EXPRESSION "heap-canary.elf: the image links heap or exception symbols" LABELS target)
  endif()
endif()
