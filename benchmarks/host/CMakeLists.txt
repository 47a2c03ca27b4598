find_package(benchmark REQUIRED)

add_executable(turner-bench-control control_tick_benchmark.cpp)
target_link_libraries(turner-bench-control PRIVATE turner_common benchmark::benchmark)
turner_host_code(turner-bench-control)
