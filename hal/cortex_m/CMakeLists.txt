# Cortex-M backend: startup, linker script, SysTick, the MPS2 UART, semihosting console. An object library,
# so that the vector table and reset code are always linked into an image.
add_library(turner_hal_cortex_m OBJECT
  src/cmsdk_uart.cpp
  src/console.cpp
  src/semihosting.cpp
  src/stack_watermark.cpp
  src/startup.cpp
  src/systick.cpp
)
target_include_directories(turner_hal_cortex_m PUBLIC include)
target_link_libraries(turner_hal_cortex_m PUBLIC turner_hal)
turner_embedded_code(turner_hal_cortex_m)
set(TURNER_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld CACHE INTERNAL "")
