#include "algorithms/common/normalizer_io.h"

#include <span>
#include <vector>

#include "core/io/array.h"
#include "core/io/attribute.h"

namespace uavmarl {

void save_value_norm(h5::Location group, const std::optional<ValueNormalizer>& norm) {
  if (!norm) return;
  const ValueNormalizer::State state = norm->state();
  h5::write_double_attr(group, "value_norm_count", state.count);
  h5::write_double_attr(group, "value_norm_mean", state.mean);
  h5::write_double_attr(group, "value_norm_m2", state.m2);
}

void load_value_norm(h5::Location group, std::optional<ValueNormalizer>& norm) {
  if (!norm) return;
  if (!h5::has_attr(group, "value_norm_count")) {
    norm.reset();
    return;
  }
  norm->set_state({h5::read_double_attr(group, "value_norm_count"),
                   h5::read_double_attr(group, "value_norm_mean"),
                   h5::read_double_attr(group, "value_norm_m2")});
}

void save_obs_norm(h5::Location group, const ObsNormalizer& norm) {
  const ObsNormalizer::State state = norm.state();
  h5::write_double_attr(group, "obs_norm_count", state.count);
  const std::vector<hsize_t> dims = {state.mean.size()};
  h5::write_array(group, "obs_norm_mean", std::span<const double>(state.mean), dims);
  h5::write_array(group, "obs_norm_m2", std::span<const double>(state.m2), dims);
}

void load_obs_norm(h5::Location group, ObsNormalizer& norm) {
  norm.set_state({h5::read_double_attr(group, "obs_norm_count"),
                  h5::read_array<double>(group, "obs_norm_mean").data,
                  h5::read_array<double>(group, "obs_norm_m2").data});
}

}  // namespace uavmarl
