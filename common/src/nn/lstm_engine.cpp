#include "turner/nn/lstm_engine.hpp"

namespace turner::nn {

const char* describe(BindError e) {
  switch (e) {
    case BindError::wrong_scheme:
      return "the model's quantisation scheme is not the one this inference path runs: use the float path for "
             "float32 blobs and the fixed-point path for int8 blobs";
    case BindError::beyond_capacity:
      return "the model has more layers or units than this inference path was built for: export a smaller model or "
             "build the engine with a larger capacity";
  }
  return "the model cannot be run by this inference path";
}

}  // namespace turner::nn
