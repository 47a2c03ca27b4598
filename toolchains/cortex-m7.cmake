# Cortex-M7 with double-precision FPU, as on QEMU's mps2-an500.
set(TURNER_CPU_FLAGS -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard)
set(TURNER_TARGET_NAME cortex-m7)
set(TURNER_QEMU_MACHINE mps2-an500)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
