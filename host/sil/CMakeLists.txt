# The software-in-the-loop plant: the MuJoCo world, servos, operator, cameras and judges.
add_library(turner_sil STATIC
  src/autonomous_trial.cpp
  src/cameras.cpp
  src/contact_filter.cpp
  src/demonstration.cpp
  src/demonstration_set.cpp
  src/dynamixel_rig.cpp
  src/kinematics.cpp
  src/mjcf.cpp
  src/object_end.cpp
  src/operator.cpp
  src/scene.cpp
  src/servo.cpp
  src/sil_config.cpp
  src/survey.cpp
  src/task_plan.cpp
  src/world.cpp
)
target_include_directories(turner_sil PUBLIC include)
find_library(TURNER_EGL_LIBRARY EGL REQUIRED)
target_link_libraries(turner_sil PUBLIC turner_common turner_hal turner_hal_sil turner_hal_dynamixel turner_firmware turner_mujoco turner_vision turner_dataset
                      PRIVATE fmt::fmt Eigen3::Eigen ${TURNER_EGL_LIBRARY})
turner_host_code(turner_sil)
