find_package(benchmark REQUIRED)

add_executable(turner-bench-control control_tick_benchmark.cpp)
target_link_libraries(turner-bench-control PRIVATE turner_common benchmark::benchmark)
turner_host_code(turner-bench-control)

add_executable(turner-bench-nn-training nn_training_benchmark.cpp)
target_link_libraries(turner-bench-nn-training PRIVATE turner_nn_host benchmark::benchmark)
turner_host_code(turner-bench-nn-training)

add_executable(turner-bench-nn-inference nn_inference_benchmark.cpp)
target_link_libraries(turner-bench-nn-inference PRIVATE turner_common benchmark::benchmark)
turner_host_code(turner-bench-nn-inference)

add_executable(turner-bench-sil sil_trial_benchmark.cpp)
target_link_libraries(turner-bench-sil PRIVATE turner_sil benchmark::benchmark)
turner_host_code(turner-bench-sil)
