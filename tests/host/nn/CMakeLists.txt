add_executable(turner-tests-nn
  gradient_check_test.cpp
  episode_sequences_test.cpp
  fixed_point_test.cpp
  model_blob_test.cpp
  training_test.cpp
  base_yaw_rotation_test.cpp
  weight_product_test.cpp
)
target_link_libraries(turner-tests-nn PRIVATE turner_nn_host GTest::gtest_main)
turner_host_code(turner-tests-nn)
turner_gtests(turner-tests-nn UNIT "*")

add_test(NAME nn_cli_pipeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_pipeline_test.sh $<TARGET_FILE:turner>)
set_tests_properties(nn_cli_pipeline PROPERTIES LABELS unit TIMEOUT 120)
add_dependencies(turner-unit-tests turner)
