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
add_subdirectory(firmware)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(tests/target)
  add_subdirectory(benchmarks/target)
else()
  enable_testing()
  add_subdirectory(tools)
  add_subdirectory(host)
  add_subdirectory(tests/host)
  add_subdirectory(benchmarks/host)
  include(cmake/CortexMBuilds.cmake)
endif()
