#include "core/results/run_metadata.h"

#include <unistd.h>

#include <array>
#include <ctime>

#include "core/io/attribute.h"
#include "core/nn/precision.h"
#include "core/version.h"

namespace uavmarl {

std::string utc_timestamp_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

namespace {
std::string host_name() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "unknown";
  return name.data();
}
}  // namespace

void write_run_metadata(h5::File& file, const RunMetadata& metadata) {
  h5::write_string_attr(file, "uavmarl_version", version());
  h5::write_string_attr(file, "git_commit", git_commit());
  h5::write_string_attr(file, "created_utc", utc_timestamp_now());
  h5::write_string_attr(file, "command_line", metadata.command_line);
  h5::write_string_attr(file, "config", metadata.config_ini);
  h5::write_string_attr(file, "algorithm", metadata.algorithm);
  // Seeds are full 64-bit values; the text form keeps every bit for any reader.
  h5::write_string_attr(file, "seed", std::to_string(metadata.seed));
  h5::write_int_attr(file, "threads", metadata.threads);
  h5::write_string_attr(file, "hostname", host_name());
  if (!metadata.nn_precision.empty()) {
    h5::write_string_attr(file, "nn_precision", metadata.nn_precision);
  }
  h5::write_string_attr(file, "cpu_isa", nn::detected_cpu_features().isa());
  h5::write_string_attr(file, "onednn_version", nn::onednn_version());
}

}  // namespace uavmarl
