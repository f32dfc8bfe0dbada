// A RolloutModel (rollout_model.h) that feeds another the observations normalised by an
// ObsNormalizer's frozen scale (obs_normalizer.h): what the network acts and bootstraps on
// during sampling, while the rollout keeps the raw observations for the moments' update.
// Its buffers are sized once, for AGENTS columns.
#pragma once

#include "algorithms/common/obs_normalizer.h"
#include "algorithms/common/rollout_model.h"

namespace uavmarl {

class NormalizingModel final : public RolloutModel {
 public:
  NormalizingModel(RolloutModel& inner, const ObsNormalizer& norm, int agents)
      : inner_(inner), norm_(norm), buffer_(norm.size(), agents) {}

  PolicyValue step(const nn::ConstMatrixRef<float>& obs) override {
    return inner_.step(normalized(obs));
  }
  nn::ConstMatrixMap<float> bootstrap_values(const nn::ConstMatrixRef<float>& obs,
                                             int first_agent) override {
    return inner_.bootstrap_values(normalized(obs), first_agent);
  }
  void end_episode(int agent) override { inner_.end_episode(agent); }

 private:
  nn::ConstMatrixMap<float> normalized(const nn::ConstMatrixRef<float>& obs) {
    nn::MatrixMap<float> out(buffer_.data(), obs.rows(), obs.cols());
    norm_.apply(obs, out);
    return nn::ConstMatrixMap<float>(buffer_.data(), obs.rows(), obs.cols());
  }

  RolloutModel& inner_;
  const ObsNormalizer& norm_;
  nn::Matrix<float> buffer_;
};

}  // namespace uavmarl
