add_library(turner_sim STATIC src/teleop_rig_run.cpp)
target_include_directories(turner_sim PUBLIC include)
target_link_libraries(turner_sim PUBLIC turner_common)
turner_host_code(turner_sim)
