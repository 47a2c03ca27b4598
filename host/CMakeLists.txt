find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Debian's mujoco CMake package names include paths of packages it does not depend on
# (libqhull_r), so the library is found directly.
find_library(TURNER_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(TURNER_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
add_library(turner_mujoco INTERFACE)
target_link_libraries(turner_mujoco INTERFACE ${TURNER_MUJOCO_LIBRARY})
target_include_directories(turner_mujoco SYSTEM INTERFACE ${TURNER_MUJOCO_INCLUDE})

add_subdirectory(cpu_level)
add_subdirectory(vision)
add_subdirectory(dataset)
add_subdirectory(nn)
add_subdirectory(sim)
add_subdirectory(sil)
add_subdirectory(selfsup)
add_subdirectory(device)
add_subdirectory(link)

add_executable(turner
  turner/demonstration_source.cpp
  turner/device_session.cpp
  turner/dynamixel_check_command.cpp
  turner/episode_plots.cpp
  turner/flash_command.cpp
  turner/logs_command.cpp
  turner/main.cpp
  turner/mode_command.cpp
  turner/model_command.cpp
  turner/prediction_report.cpp
  turner/progress.cpp
  turner/quantize_command.cpp
  turner/trial_command.cpp
  turner/selfsup_command.cpp
  turner/sil_commands.cpp
  turner/servo_emulator_command.cpp
  turner/status_command.cpp
  turner/teleop_rig_command.cpp
  turner/train_command.cpp
)
target_link_libraries(turner PRIVATE turner_cpu_level turner_sim turner_sil turner_selfsup turner_nn_host turner_link turner_firmware CLI11::CLI11 fmt::fmt)
turner_host_code(turner)
