# Compile options by kind of code.
#
# common/ and firmware/ (and everything linked into a firmware image) are freestanding:
# no exceptions, no RTTI, warnings are errors, every implicit narrowing and every silent
# float→double promotion is an error.
set(TURNER_EMBEDDED_OPTIONS
    -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow)

function(turner_embedded_code target)
  target_compile_options(${target} PRIVATE ${TURNER_EMBEDDED_OPTIONS})
endfunction()

# Host-only code (the tool, tests, benchmarks): warnings are errors too, exceptions allowed.
function(turner_host_code target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()
