# The Cortex-M builds, run from the host build so that one `ctest` covers both: each CPU is
# a separate CMake build of this same source tree with its toolchain file, and the host
# build's tests run its images under qemu-system-arm.
option(TURNER_CORTEX_M "Build the Cortex-M4F and Cortex-M7 targets and test them under QEMU" ON)
if(NOT TURNER_CORTEX_M)
  return()
endif()

find_program(TURNER_ARM_GXX arm-none-eabi-g++)
find_program(TURNER_QEMU_ARM qemu-system-arm)
if(NOT TURNER_ARM_GXX OR NOT TURNER_QEMU_ARM)
  message(FATAL_ERROR "The Cortex-M builds need arm-none-eabi-g++ and qemu-system-arm: install "
                      "gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi qemu-system-arm "
                      "(./run does), or configure with -DTURNER_CORTEX_M=OFF")
endif()

include(ExternalProject)
set(TURNER_TARGETS cortex-m4f cortex-m7)
set(TURNER_QEMU_MACHINE_cortex-m4f mps2-an386)
set(TURNER_QEMU_MACHINE_cortex-m7 mps2-an500)

foreach(target IN LISTS TURNER_TARGETS)
  ExternalProject_Add(${target}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${CMAKE_BINARY_DIR}/${target}
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/toolchains/${target}.cmake
      -DCMAKE_BUILD_TYPE=Release
      -DTURNER_STACK_TOOL=$<TARGET_FILE:turner-stack-depth>
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON
    DEPENDS turner-stack-depth)
  set(TURNER_TARGET_DIR_${target} ${CMAKE_BINARY_DIR}/${target})
endforeach()

# turner_target_test(NAME IMAGE [EXPECT_FROM host-executable]): runs a target image under
# QEMU on each CPU, in instruction-counting mode (virtual time, idle skipped, repeatable);
# with EXPECT_FROM its output must equal the host program's, byte for byte.
set(TURNER_QEMU_RUN ${PROJECT_SOURCE_DIR}/tools/qemu-run)
function(turner_target_test name image)
  cmake_parse_arguments(ARG "" "EXPECT_FROM" "" ${ARGN})
  foreach(target IN LISTS TURNER_TARGETS)
    set(elf ${TURNER_TARGET_DIR_${target}}/images/${image}.elf)
    if(ARG_EXPECT_FROM)
      add_test(NAME ${target}.${name}
               COMMAND ${TURNER_QEMU_RUN} --machine ${TURNER_QEMU_MACHINE_${target}} --icount --expect-from
                       $<TARGET_FILE:${ARG_EXPECT_FROM}> ${elf})
    else()
      add_test(NAME ${target}.${name}
               COMMAND ${TURNER_QEMU_RUN} --machine ${TURNER_QEMU_MACHINE_${target}} --icount ${elf})
    endif()
    set_tests_properties(${target}.${name} PROPERTIES LABELS "target;${target}" TIMEOUT 120)
  endforeach()
endfunction()
