# On-target benchmarks: run with tools/qemu-run --icount (./run bench does).
turner_firmware_image(control-tick-bench SOURCES control_tick_bench.cpp LIBRARIES turner_common)
turner_firmware_image(nn-step-bench SOURCES nn_step_bench.cpp LIBRARIES turner_common)
turner_firmware_image(dynamixel-cycle-bench SOURCES dynamixel_cycle_bench.cpp LIBRARIES turner_common turner_hal_dynamixel)
target_link_libraries(dynamixel-cycle-bench PRIVATE turner_hal_dynamixel)
