# Hardware interfaces (include/) and their backends.
add_library(turner_hal INTERFACE)
target_include_directories(turner_hal INTERFACE include)
target_link_libraries(turner_hal INTERFACE turner_common)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(cortex_m)
else()
  add_library(turner_hal_host STATIC host/src/console.cpp)
  target_link_libraries(turner_hal_host PUBLIC turner_hal)
  turner_host_code(turner_hal_host)
endif()

add_library(turner_hal_model INTERFACE)
target_include_directories(turner_hal_model INTERFACE model/include)
target_link_libraries(turner_hal_model INTERFACE turner_hal)
