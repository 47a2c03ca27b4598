add_executable(turner-tests-sil
  completion_time_detector_test.cpp
  contact_filter_test.cpp
  friction_test.cpp
  leader_model_test.cpp
  dataset_test.cpp
  object_end_test.cpp
  sil_trial_test.cpp
  vision_test.cpp
)
target_link_libraries(turner-tests-sil PRIVATE turner_sil turner_vision turner_dataset GTest::gtest_main)
turner_host_code(turner-tests-sil)
gtest_discover_tests(turner-tests-sil DISCOVERY_TIMEOUT 60 PROPERTIES LABELS host)
