find_package(GTest REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/TurnerTests.cmake)

add_executable(turner-tests-common
  bilateral_rig_test.cpp
  controller_config_test.cpp
  crc32_test.cpp
  disturbance_observer_test.cpp
  four_channel_law_test.cpp
  lag_matched_reaction_test.cpp
  limit_report_test.cpp
  pseudo_differentiator_test.cpp
  reaction_force_observer_test.cpp
  scalar_test.cpp
  text_buffer_test.cpp
)
target_link_libraries(turner-tests-common PRIVATE turner_common turner_sim GTest::gtest_main)
turner_host_code(turner-tests-common)
turner_gtests(turner-tests-common UNIT "*")
add_subdirectory(nn)
add_subdirectory(wire)
add_subdirectory(sil)
add_subdirectory(selfsup)
add_subdirectory(dynamixel)
