#include "core/run/run_schema.h"

#include "core/config/run_keys.h"
#include "core/env/env_keys.h"
#include "core/nn/precision.h"
#include "core/run/sweep_section.h"
#include "core/train/train_keys.h"

namespace uavmarl {

config::Schema run_schema(const Registry& registry) {
  config::Schema schema;
  config::declare_run_keys(schema);
  declare_train_keys(schema);
  declare_env_keys(schema);
  nn::declare_nn_keys(schema);
  for (const AlgorithmEntry* entry : registry.algorithms()) {
    if (entry->declare_keys) entry->declare_keys(schema);
  }
  // Last, so their [sweep] section follows the keys they sweep; an experiment file that
  // describes a sweep then also reads in train and eval.
  sweep::declare_sweep_keys(schema);
  return schema;
}

}  // namespace uavmarl
