# The start-up check of the host build's instruction-set level, linked into the executables a
# user runs. Only for a named x86-64 level: a native build runs where it was built.
add_library(turner_cpu_level INTERFACE)
if(TURNER_HOST_MARCH MATCHES "^x86-64")
  add_library(turner_cpu_level_object OBJECT cpu_level_check.cpp)
  target_compile_definitions(turner_cpu_level_object PRIVATE TURNER_HOST_MARCH="${TURNER_HOST_MARCH}")
  # The last -march wins: the check is compiled for the baseline, whatever the build's level.
  target_compile_options(turner_cpu_level_object PRIVATE -march=x86-64)
  turner_host_code(turner_cpu_level_object)
  target_sources(turner_cpu_level INTERFACE $<TARGET_OBJECTS:turner_cpu_level_object>)
endif()
