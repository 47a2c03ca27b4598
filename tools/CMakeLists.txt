add_executable(turner-stack-depth stack_depth/main.cpp)
turner_host_code(turner-stack-depth)
