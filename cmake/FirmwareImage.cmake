# turner_firmware_image(NAME SOURCES ... [LIBRARIES ...])
#
# A Cortex-M ELF image with the project's startup and linker script. After linking it is
# inspected (check_image.cmake): the build fails if any heap or exception-runtime symbol is
# in it, and it prints the image's flash and RAM use and its deepest static stack use.
set(TURNER_CHECK_IMAGE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/check_image.cmake)

function(turner_firmware_image name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:turner_hal_cortex_m>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE turner_hal_cortex_m ${ARG_LIBRARIES})
  target_link_options(${name} PRIVATE -T${TURNER_LINKER_SCRIPT} -Wl,-Map=$<TARGET_FILE:${name}>.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${TURNER_LINKER_SCRIPT})
  turner_embedded_code(${name})

  # Call-graph files of every object that can be in the image, for the stack analysis.
  # Joined with '|' because a ';' list would be split into separate command arguments.
  set(objects "$<JOIN:$<TARGET_OBJECTS:${name}>,|>|$<JOIN:$<TARGET_OBJECTS:turner_hal_cortex_m>,|>")
  foreach(lib IN LISTS ARG_LIBRARIES)
    string(APPEND objects "|$<JOIN:$<TARGET_OBJECTS:${lib}>,|>")
  endforeach()
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND}
      -DELF=$<TARGET_FILE:${name}>
      -DNM=${CMAKE_NM}
      -DSIZE=${CMAKE_SIZE}
      -DTARGET_NAME=${TURNER_TARGET_NAME}
      -DSTACK_TOOL=${TURNER_STACK_TOOL}
      "-DOBJECTS=${objects}"
      -P ${TURNER_CHECK_IMAGE_SCRIPT}
    VERBATIM)
endfunction()
