#include "algorithms/common/learner_checkpoint.h"

#include "core/checkpoint/parameter_io.h"
#include "core/checkpoint/rng_io.h"
#include "core/io/group.h"

namespace uavmarl {

void save_learner_checkpoint(h5::Location group, const nn::ParameterSet<float>& params,
                             const nn::Adam<float>& adam, const Rng* rng) {
  nn::save_parameters(h5::require_group(group, "parameters"), params);
  nn::save_adam_state(h5::require_group(group, "adam"), adam);
  if (rng) save_rng(group, "rng_state", *rng);
}

void load_learner_checkpoint(h5::Location group, nn::ParameterSet<float>& params,
                             nn::Adam<float>& adam, Rng* rng) {
  nn::load_parameters(h5::open_group(group, "parameters"), params);
  nn::load_adam_state(h5::open_group(group, "adam"), adam);
  if (rng) load_rng(group, "rng_state", *rng);
}

}  // namespace uavmarl
