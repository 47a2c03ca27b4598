# Episodes (one HDF5 file each) and the dataset manifest.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURNER_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
find_package(nlohmann_json REQUIRED)
add_library(turner_dataset STATIC
  src/episode_file.cpp
  src/manifest.cpp
)
target_include_directories(turner_dataset PUBLIC include)
target_link_libraries(turner_dataset PUBLIC turner_common turner_vision PRIVATE PkgConfig::TURNER_HDF5 nlohmann_json::nlohmann_json)
turner_host_code(turner_dataset)
