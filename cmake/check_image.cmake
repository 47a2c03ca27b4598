# Inspects a linked firmware image (run by turner_firmware_image after each link).
#  1. Fails if the image contains the heap or the C++ exception runtime.
#  2. Prints flash and RAM use.
#  3. Prints the deepest static stack use from the -fcallgraph-info files.
cmake_minimum_required(VERSION 3.25)
get_filename_component(image ${ELF} NAME)

execute_process(COMMAND ${NM} --defined-only ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${image}: cannot list symbols with ${NM}")
endif()
# malloc family (and newlib's reentrant _r forms), operator new/delete in every mangling, the
# exception allocator, throw, personality routine and unwinder.
set(forbidden
    "malloc" "_malloc_r" "free" "_free_r" "calloc" "_calloc_r" "realloc" "_realloc_r" "_sbrk" "_sbrk_r"
    "_Znwj" "_Znaj" "_ZnwjRKSt9nothrow_t" "_ZnajRKSt9nothrow_t" "_ZnwjSt11align_val_t"
    "_ZdlPv" "_ZdaPv" "_ZdlPvj" "_ZdaPvj"
    "__cxa_allocate_exception" "__cxa_throw" "__cxa_begin_catch" "__gxx_personality_v0"
    "_Unwind_Resume" "_Unwind_RaiseException" "__aeabi_unwind_cpp_pr0")
set(found "")
string(REPLACE "\n" ";" lines "${symbols}")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^[0-9a-fA-F]+ [A-Za-z] " "" name "${line}")
  if(name IN_LIST forbidden)
    list(APPEND found ${name})
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "${image}: the image links heap or exception symbols: ${found}. "
                      "Firmware must not allocate or throw; find the caller in ${image}.map.")
endif()

execute_process(COMMAND ${SIZE} -A ${ELF} OUTPUT_VARIABLE sections RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${image}: cannot read section sizes with ${SIZE}")
endif()
set(flash 0)
set(ram 0)
set(stack 0)
string(REPLACE "\n" ";" lines "${sections}")
foreach(line IN LISTS lines)
  if(line MATCHES "^(\\.[A-Za-z_.]+) +([0-9]+) +([0-9]+)")
    set(section ${CMAKE_MATCH_1})
    set(bytes ${CMAKE_MATCH_2})
    if(section STREQUAL ".text" OR section STREQUAL ".ARM.exidx" OR section STREQUAL ".init_array")
      math(EXPR flash "${flash} + ${bytes}")
    elseif(section STREQUAL ".data")
      math(EXPR flash "${flash} + ${bytes}")
      math(EXPR ram "${ram} + ${bytes}")
    elseif(section STREQUAL ".bss")
      math(EXPR ram "${ram} + ${bytes}")
    elseif(section STREQUAL ".stack")
      set(stack ${bytes})
    endif()
  endif()
endforeach()
message(STATUS "${image} (${TARGET_NAME}): flash ${flash} B, RAM ${ram} B static + ${stack} B stack; no heap, no exceptions")

if(STACK_TOOL)
  set(call_graphs "")
  string(REPLACE "|" ";" OBJECTS "${OBJECTS}")
  foreach(object IN LISTS OBJECTS)
    string(REGEX REPLACE "\\.(o|obj)$" ".ci" ci "${object}")
    if(EXISTS ${ci})
      list(APPEND call_graphs ${ci})
    endif()
  endforeach()
  execute_process(COMMAND ${STACK_TOOL} --image ${image} --root main --root SysTick_Handler ${call_graphs}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${image}: stack analysis failed")
  endif()
endif()
