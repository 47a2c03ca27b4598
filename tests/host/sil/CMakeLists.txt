add_executable(turner-tests-sil
  completion_time_detector_test.cpp
  contact_filter_test.cpp
  friction_test.cpp
  leader_model_test.cpp
  dataset_test.cpp
  object_end_test.cpp
  servo_test.cpp
  sil_trial_test.cpp
  vision_test.cpp
)
# HDF5 itself for the dataset test, which edits a file to make one of an older layout.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURNER_TESTS_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
target_link_libraries(turner-tests-sil PRIVATE turner_sil turner_vision turner_dataset PkgConfig::TURNER_TESTS_HDF5 GTest::gtest_main)
turner_host_code(turner-tests-sil)
# The detector, the dataset files, the object-end names and the vision run without a world.
turner_gtests(turner-tests-sil
              UNIT "CompletionTimeDetector.*:TorqueSpeedLine.*:SilServos.*:EpisodeFile.*:Manifest.*:ObjectEndNames.*:Hsv.*:HsvMask.*:Png.*:PlateCalibration.*"
              DISCOVERY_TIMEOUT 60)
