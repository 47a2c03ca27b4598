find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(sim)

add_executable(turner
  turner/main.cpp
  turner/teleop_rig_command.cpp
)
target_link_libraries(turner PRIVATE turner_sim CLI11::CLI11 fmt::fmt)
turner_host_code(turner)
