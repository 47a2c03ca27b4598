# Base toolchain for bare-metal Arm (Debian's gcc-arm-none-eabi with newlib). A per-CPU file
# sets TURNER_CPU_FLAGS and TURNER_QEMU_MACHINE, then includes this one.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "")

# Compiler checks cannot link a program without a startup file and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

string(JOIN " " _turner_flags ${TURNER_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections
       -fstack-usage -fcallgraph-info=su)
set(CMAKE_C_FLAGS_INIT "${_turner_flags}")
set(CMAKE_CXX_FLAGS_INIT "${_turner_flags}")
set(CMAKE_ASM_FLAGS_INIT "${_turner_flags}")
# Own startup code; newlib-nano supplies memcpy and friends. No syscall stubs are linked, so
# anything that would need an OS (and malloc) fails to link instead of hiding.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
