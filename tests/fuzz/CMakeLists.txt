# libFuzzer targets (clang with -fsanitize=fuzzer, address and undefined behaviour) for what a
# device parses from outside: link frames and messages, and model blobs. Built when clang++
# is there (Debian: clang); each ctest run fuzzes for a while on a corpus kept in the build.
find_program(TURNER_CLANGXX NAMES clang++ clang++-14)
if(NOT TURNER_CLANGXX)
  message(STATUS "clang++ not found: the fuzz targets are not built (apt-get install clang)")
  return()
endif()
# The fixed-point engine stays out: clang 14 cannot evaluate its consteval activation tables
# (__builtin_exp at compile time), so the blob target runs accepted blobs on the float engine.
file(GLOB_RECURSE turner_fuzz_common_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/common/src/*.cpp)
list(FILTER turner_fuzz_common_sources EXCLUDE REGEX "fixed_lstm\\.cpp$")
set(TURNER_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz test runs")
foreach(target frame_decoder blob_parser)
  set(binary ${CMAKE_CURRENT_BINARY_DIR}/${target}_fuzz)
  add_custom_command(
    OUTPUT ${binary}
    COMMAND ${TURNER_CLANGXX} -std=c++20 -O1 -g -ffp-contract=off -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/common/include
            ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cpp ${turner_fuzz_common_sources} -o ${binary}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cpp ${turner_fuzz_common_sources}
    COMMENT "libFuzzer target ${target}_fuzz"
    VERBATIM)
  add_custom_target(${target}_fuzz_binary ALL DEPENDS ${binary})
  add_test(NAME fuzz_${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${binary} ${TURNER_FUZZ_SECONDS}
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus-${target} $<$<STREQUAL:${target},blob_parser>:$<TARGET_FILE:turner>>)
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
