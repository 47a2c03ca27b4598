# The host side of the S2SM model: episodes → sequences, the Eigen trainer, the quantiser,
# model blobs, evaluation and loss curves.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_library(turner_nn_host STATIC
  src/adam.cpp
  src/base_yaw_rotation.cpp
  src/batch.cpp
  src/blob_writer.cpp
  src/bptt.cpp
  src/byte_io.cpp
  src/checkpoint.cpp
  src/compensated_rounding.cpp
  src/dataset_split.cpp
  src/demonstrations.cpp
  src/episode_sequences.cpp
  src/evaluation.cpp
  src/float_export.cpp
  src/loaded_model.cpp
  src/loss_curve.cpp
  src/min_max.cpp
  src/parameters.cpp
  src/quantiser.cpp
  src/synthetic_demonstrations.cpp
  src/trainer.cpp
  src/training_data.cpp
  src/training_run.cpp
)
target_include_directories(turner_nn_host PUBLIC include)
target_link_libraries(turner_nn_host PUBLIC turner_dataset)
target_link_libraries(turner_nn_host PUBLIC turner_common Eigen3::Eigen fmt::fmt Threads::Threads)
turner_host_code(turner_nn_host)
