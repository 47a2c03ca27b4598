# Test tiers: each test carries one of the labels `unit` (no MuJoCo scenario, no QEMU, no VM:
# `ctest -L unit`, built by the target turner-unit-tests), `scenario` (a MuJoCo world),
# `target` (images under QEMU), `e2e` (the tool against device processes) or `fuzz`.
include(GoogleTest)
add_custom_target(turner-unit-tests)

# turner_gtests(TARGET [UNIT filter] [DISCOVERY_TIMEOUT s] [TIMEOUT s]): registers the tests of
# a GoogleTest executable. UNIT is a gtest filter (`*` for all) naming the tests of the unit
# tier; the rest are scenarios.
function(turner_gtests target)
  cmake_parse_arguments(ARG "" "UNIT;DISCOVERY_TIMEOUT;TIMEOUT" "" ${ARGN})
  if(NOT ARG_DISCOVERY_TIMEOUT)
    set(ARG_DISCOVERY_TIMEOUT 30)
  endif()
  set(timeout)
  if(ARG_TIMEOUT)
    set(timeout TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(ARG_UNIT)
    gtest_discover_tests(${target} TEST_FILTER "${ARG_UNIT}" DISCOVERY_TIMEOUT ${ARG_DISCOVERY_TIMEOUT}
                         PROPERTIES LABELS unit ${timeout})
    add_dependencies(turner-unit-tests ${target})
  endif()
  if(NOT ARG_UNIT STREQUAL "*")
    set(filter)
    if(ARG_UNIT)
      set(filter TEST_FILTER "-${ARG_UNIT}")
    endif()
    gtest_discover_tests(${target} ${filter} DISCOVERY_TIMEOUT ${ARG_DISCOVERY_TIMEOUT}
                         PROPERTIES LABELS scenario ${timeout})
  endif()
endfunction()
