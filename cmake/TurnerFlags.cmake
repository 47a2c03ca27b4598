# Compile options by kind of code.
#
# Warnings are errors, except in the sanitized build (TURNER_SANITIZE below): GCC 12 raises
# false -Wmaybe-uninitialized and -Wstringop-overflow warnings on the standard library under
# ASan's instrumentation, and the plain build of the same sources holds the warnings.
option(TURNER_SANITIZE "Build the host code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TURNER_SANITIZE)
  set(TURNER_WERROR)
else()
  set(TURNER_WERROR -Werror)
endif()
#
# common/ and firmware/ (and everything linked into a firmware image) are freestanding:
# no exceptions, no RTTI, warnings are errors, every implicit narrowing and every silent
# float→double promotion is an error.
set(TURNER_EMBEDDED_OPTIONS
    -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -Wall -Wextra ${TURNER_WERROR} -Wconversion -Wdouble-promotion -Wshadow)

function(turner_embedded_code target)
  target_compile_options(${target} PRIVATE ${TURNER_EMBEDDED_OPTIONS})
endfunction()

# Host-only code (the tool, tests, benchmarks): warnings are errors too, exceptions allowed.
function(turner_host_code target)
  target_compile_options(${target} PRIVATE -Wall -Wextra ${TURNER_WERROR})
endfunction()

# The host build's instruction-set level, one for every host object: Eigen's kernels (the
# trainer's products, weight_product.hpp) are inline templates whose code and rounding order
# follow it, so objects compiled at two levels would hold two versions of one function.
# x86-64-v3 (AVX2, FMA: Intel since 2013, AMD since 2015) keeps most of the trainer's speed
# and gives the same bits on every such machine; -DTURNER_NATIVE=ON tunes for this machine's
# CPU instead (AVX-512 where there is one), whose results repeat only on the same CPU model.
if(NOT CMAKE_CROSSCOMPILING)
  option(TURNER_NATIVE "Tune the host build for this machine's CPU (-march=native)" OFF)
  set(TURNER_HOST_ISA "x86-64-v3" CACHE STRING "The host build's -march level on x86-64 (x86-64-v2, -v3, -v4)")
  if(TURNER_NATIVE)
    set(TURNER_HOST_MARCH native)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    set(TURNER_HOST_MARCH ${TURNER_HOST_ISA})
  endif()
  if(TURNER_NATIVE)
    # GCC 12's AVX-512 intrinsics (avx512fintrin.h's deliberately undefined registers) trip
    # -Wmaybe-uninitialized inside Eigen; the default build keeps the warning.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  if(TURNER_HOST_MARCH)
    add_compile_options(-march=${TURNER_HOST_MARCH})
    message(STATUS "turner: host code built for -march=${TURNER_HOST_MARCH}")
  endif()

  # AddressSanitizer and UndefinedBehaviorSanitizer over the host code (./run test builds the
  # unit tier so); any report ends the test that made it. -O1 with line tables: under the
  # instrumentation -O2 takes three times as long to compile (Eigen's kernels above all).
  if(TURNER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1
                        -Wno-maybe-uninitialized -Wno-stringop-overflow)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()
