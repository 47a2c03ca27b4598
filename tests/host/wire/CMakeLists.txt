add_executable(turner-tests-wire
  device_test.cpp
  framing_test.cpp
  isotp_test.cpp
  messages_test.cpp
  weight_slots_test.cpp
)
target_link_libraries(turner-tests-wire PRIVATE turner_firmware turner_hal_model turner_hal_sil turner_nn_host GTest::gtest_main)
turner_host_code(turner-tests-wire)
turner_gtests(turner-tests-wire UNIT "*")
