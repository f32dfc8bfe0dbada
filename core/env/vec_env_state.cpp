#include "core/env/vec_env_state.h"

#include "core/error.h"

namespace uavmarl {

// Implemented on the env-state branch.
void save_vec_env_state(h5::Location, const VecEnv&) {
  throw RunError("save_vec_env_state: not implemented yet");
}
void load_vec_env_state(h5::Location, VecEnv&) {
  throw RunError("load_vec_env_state: not implemented yet");
}

}  // namespace uavmarl
