# Freestanding C++: the control law, observers, models and formats shared by firmware and host.
add_library(turner_common STATIC
  src/arm_model.cpp
  src/bilateral_controller.cpp
  src/completion_time_detector.cpp
  src/controller_config.cpp
  src/crc32.cpp
  src/four_channel_law.cpp
  src/limit_report.cpp
  src/nn/blob_error.cpp
  src/nn/fixed_lstm.cpp
  src/nn/float_lstm.cpp
  src/nn/lstm_engine.cpp
  src/nn/model_blob.cpp
  src/nn/s2sm_io.cpp
  src/reaction_force_observer.cpp
  src/scalar.cpp
  src/text_buffer.cpp
  src/wire/cobs.cpp
  src/wire/device_error.cpp
  src/wire/isotp.cpp
  src/wire/joint_fault.cpp
  src/wire/messages.cpp
  src/wire/mode.cpp
  src/wire/serial_frame.cpp
  src/wire/telemetry.cpp
)
target_include_directories(turner_common PUBLIC include)
turner_embedded_code(turner_common)
