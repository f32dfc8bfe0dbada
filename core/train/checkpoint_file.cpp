#include "core/train/checkpoint_file.h"

#include "core/io/atomic_file.h"
#include "core/io/group.h"
#include "core/io/table_io.h"

namespace uavmarl {

std::filesystem::path checkpoint_path_for(const std::filesystem::path& result_path) {
  std::filesystem::path path = result_path;
  path += ".ckpt";
  return path;
}

void write_checkpoint_group(h5::Location group, const Algorithm& algorithm,
                            const TrainProgress& progress) {
  algorithm.save(group);
  algorithm.save_sampler(h5::require_group(group, "sampler"));
  progress.save(h5::require_group(group, "loop"));
}

void read_checkpoint_group(h5::Location group, Algorithm& algorithm, TrainProgress& progress) {
  algorithm.load(group);
  algorithm.load_sampler(h5::open_group(group, "sampler"));
  progress.load(h5::open_group(group, "loop"));
}

void save_checkpoint_file(const std::filesystem::path& path, const RunMetadata& metadata,
                          const TrainCurve& curve, const Algorithm& algorithm,
                          const TrainProgress& progress) {
  h5::AtomicOutputFile out(path, h5::ExistingFile::kReplace);
  write_run_metadata(out.file(), metadata);
  h5::write_table(out.file(), "train/curve", curve.rows());
  write_checkpoint_group(h5::create_group(out.file(), "train/checkpoint"), algorithm, progress);
  out.commit();
}

}  // namespace uavmarl
