# Images, the paper's HSV binarisation and the camera calibration: no simulation in here, so
# the same code judges real camera images.
find_package(PNG REQUIRED)
add_library(turner_vision STATIC
  src/hsv_mask.cpp
  src/image.cpp
  src/plate_calibration.cpp
)
target_include_directories(turner_vision PUBLIC include)
target_link_libraries(turner_vision PUBLIC PNG::PNG PRIVATE Eigen3::Eigen)
turner_host_code(turner_vision)
