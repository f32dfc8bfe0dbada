#include "core/bench/osm_bench.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "core/osm/city_file.h"
#include "core/osm/synthetic_extract.h"

namespace uavmarl {
namespace {

namespace fs = std::filesystem;

// A private folder for the extracts, removed however the bench ends.
class TemporaryFolder {
 public:
  TemporaryFolder()
      : path_(fs::temp_directory_path() / ("uavmarl-bench-osm-" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// What `scenario --osm` does before printing (core/osm/city_file.h).
double import_once(const std::string& extract, const fs::path& csv_path, const EnvConfig& config,
                   int threads) {
  const auto start = std::chrono::steady_clock::now();
  osm::write_city_file({extract, {}, threads}, config, csv_path.string(),
                       h5::ExistingFile::kReplace);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<BenchRow> bench_osm(const EnvConfig& config, const OsmBenchOptions& options) {
  const TemporaryFolder folder;
  std::vector<BenchRow> rows;
  for (const char* format : {"xml", "pbf"}) {
    const std::string extract =
        (folder.path() / (std::string("synthetic.osm") + (format[0] == 'p' ? ".pbf" : "")))
            .string();
    osm::write_synthetic_extract(extract, {options.nodes, 1}, config);
    BenchRow row{"osm", std::string("osm_import_") + format, 0, options.threads, 0, 0, 0, 0, "s",
                 0};
    std::vector<double> samples;
    for (int r = 0; r < options.repeats; ++r) {
      samples.push_back(
          import_once(extract, folder.path() / "facilities.csv", config, options.threads));
    }
    fill_statistics(row, samples);
    row.ratio = row.median / kOsmImportTarget_s;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace uavmarl
