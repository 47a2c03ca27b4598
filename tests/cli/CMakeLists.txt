# Command-line checks of the turner tool: bad input gives one clear line and a non-zero exit.

add_test(NAME cli_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:turner>
                                    $<TARGET_FILE:turner-device>)
set_tests_properties(cli_bad_input PROPERTIES LABELS unit TIMEOUT 60)
add_dependencies(turner-unit-tests turner turner-device)
