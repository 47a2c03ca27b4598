cmake_minimum_required(VERSION 3.25)
project(turner VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Floating-point results must be the same on every target: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)

include(cmake/TurnerFlags.cmake)

add_subdirectory(common)
add_subdirectory(hal)

if(CMAKE_CROSSCOMPILING)
  # Every executable of a Cortex-M build is a firmware image, collected in one folder.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/images)
  include(cmake/FirmwareImage.cmake)
  add_subdirectory(firmware)
  add_subdirectory(tests/target)
  add_subdirectory(benchmarks/target)
else()
  enable_testing()
  add_subdirectory(firmware)
  add_subdirectory(tools)
  include(cmake/CortexMBuilds.cmake)
  add_subdirectory(host)
  add_subdirectory(tests/host)
  add_subdirectory(tests/target)
  add_subdirectory(tests/e2e)
  add_subdirectory(tests/socketcan)
  add_subdirectory(tests/fuzz)
  add_subdirectory(benchmarks/host)
endif()
