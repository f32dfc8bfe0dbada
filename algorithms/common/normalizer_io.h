// The normalisers' running moments in a checkpoint group, for every learner that keeps
// them (ppo and its variants, ppo-lstm): a value normaliser (value_normalizer.h) as the
// attributes value_norm_count, value_norm_mean and value_norm_m2; an observation
// normaliser (obs_normalizer.h) as the attribute obs_norm_count and the datasets
// obs_norm_mean and obs_norm_m2, one value per feature.
#pragma once

#include <optional>

#include "algorithms/common/obs_normalizer.h"
#include "algorithms/common/value_normalizer.h"
#include "core/io/location.h"

namespace uavmarl {

// Writes NORM's moments, when there is one.
void save_value_norm(h5::Location group, const std::optional<ValueNormalizer>& norm);
// Reads them into NORM, when there is one. A checkpoint without them was written by a
// run that did not normalise (one from before a variant's default turned normalisation
// on): NORM is reset, so that the run goes on as it was trained.
void load_value_norm(h5::Location group, std::optional<ValueNormalizer>& norm);

void save_obs_norm(h5::Location group, const ObsNormalizer& norm);
// Throws RunError for moments of another width, UsageError for NaN or an infinity (a
// damaged checkpoint; so does load_value_norm).
void load_obs_norm(h5::Location group, ObsNormalizer& norm);

}  // namespace uavmarl
