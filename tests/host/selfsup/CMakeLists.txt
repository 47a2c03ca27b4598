add_executable(turner-tests-selfsup
  autonomous_trial_test.cpp
  selfsup_run_test.cpp
  shard_test.cpp
)
target_link_libraries(turner-tests-selfsup PRIVATE turner_selfsup GTest::gtest_main)
turner_host_code(turner-tests-selfsup)
# The grid, the protocol's settings and the trial log run without a world.
turner_gtests(turner-tests-selfsup UNIT "SelfsupGrid.*:SelfsupProtocol.*:SelfsupTrialLog.*" DISCOVERY_TIMEOUT 60 TIMEOUT 900)
