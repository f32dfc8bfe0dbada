// What every built-in learner's save()/load() holds first (results/README.md,
// "/train/checkpoint"): its network's parameters (group `parameters`), Adam's moments and
// step (group `adam`) and the generator it samples and shuffles with (dataset
// `rng_state`), written here once for ppo and its variants, ppo-lstm, a2c and impala. Each
// learner then adds its own state beside them (the KL coefficient, normalisers, IMPALA's
// weights version).
#pragma once

#include "core/io/location.h"
#include "core/nn/adam.h"
#include "core/nn/parameter_set.h"
#include "core/random/rng.h"

namespace uavmarl {

// RNG null: the learner draws no random numbers of its own (IMPALA and APPO, whose actors'
// generators are sampler state).
void save_learner_checkpoint(h5::Location group, const nn::ParameterSet<float>& params,
                             const nn::Adam<float>& adam, const Rng* rng);
// Throws as core/checkpoint/parameter_io.h and rng_io.h say: UsageError for a network
// of another shape, before any parameter changes.
void load_learner_checkpoint(h5::Location group, nn::ParameterSet<float>& params,
                             nn::Adam<float>& adam, Rng* rng);

}  // namespace uavmarl
