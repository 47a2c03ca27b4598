add_executable(turner-tests-dynamixel packet_test.cpp arm_servos_test.cpp dynamixel_rig_test.cpp)
target_link_libraries(turner-tests-dynamixel PRIVATE turner_hal_dynamixel turner_sil turner_nn_host GTest::gtest_main)
turner_host_code(turner-tests-dynamixel)
# DynamixelRig.* run the firmware against MuJoCo through emulated servos.
turner_gtests(turner-tests-dynamixel UNIT "DynamixelCrc.*:DynamixelPacket.*:DynamixelArm.*:DynamixelBudget.*"
              DISCOVERY_TIMEOUT 60)
