# Cortex-M4 with single-precision FPU, as on QEMU's mps2-an386.
set(TURNER_CPU_FLAGS -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
set(TURNER_TARGET_NAME cortex-m4f)
set(TURNER_QEMU_MACHINE mps2-an386)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
