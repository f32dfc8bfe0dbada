#include "algorithms/common/normalizer_io.h"

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/array.h"
#include "core/io/attribute.h"
#include "core/io/check.h"

namespace uavmarl {
namespace {

// Running moments are finite by construction; NaN or an infinity is damage, and would
// turn every normalised observation or value into NaN.
[[noreturn]] void refuse_non_finite(const std::string& label) {
  throw UsageError("checkpoint " + label +
                   " holds NaN or an infinity (normaliser moments); the checkpoint is damaged");
}

double finite_attr(h5::Location group, const char* name) {
  const double value = h5::read_double_attr(group, name);
  if (!std::isfinite(value))
    refuse_non_finite("attribute '" + std::string(name) + "' of " + h5::object_name(group.id()));
  return value;
}

std::vector<double> finite_array(h5::Location group, const char* name) {
  std::vector<double> values = h5::read_array<double>(group, name).data;
  for (const double v : values) {
    if (!std::isfinite(v)) refuse_non_finite("dataset " + h5::child_name(group.id(), name));
  }
  return values;
}

}  // namespace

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
  norm->set_state({finite_attr(group, "value_norm_count"), finite_attr(group, "value_norm_mean"),
                   finite_attr(group, "value_norm_m2")});
}

void save_obs_norm(h5::Location group, const ObsNormalizer& norm) {
  const ObsNormalizer::State state = norm.state();
  h5::write_double_attr(group, "obs_norm_count", state.count);
  const std::vector<hsize_t> dims = {state.mean.size()};
  h5::write_array(group, "obs_norm_mean", std::span<const double>(state.mean), dims);
  h5::write_array(group, "obs_norm_m2", std::span<const double>(state.m2), dims);
}

void load_obs_norm(h5::Location group, ObsNormalizer& norm) {
  norm.set_state({finite_attr(group, "obs_norm_count"), finite_array(group, "obs_norm_mean"),
                  finite_array(group, "obs_norm_m2")});
}

}  // namespace uavmarl
