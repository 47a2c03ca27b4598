# On-target benchmarks: run with tools/qemu-run --icount (./run bench does).
turner_firmware_image(control-tick-bench SOURCES control_tick_bench.cpp LIBRARIES turner_common)
turner_firmware_image(nn-step-bench SOURCES nn_step_bench.cpp LIBRARIES turner_common)
