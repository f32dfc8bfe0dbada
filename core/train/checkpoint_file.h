// Checkpoints of a training run (results/README.md): /train/checkpoint holds the learner's state
// (what `eval --checkpoint` loads), sampler/ (environments mid-episode, recurrent states)
// and loop/ (iteration, steps, the episode window).
//
// During a run the newest checkpoint lives in its own file, NAME.h5.ckpt, beside the live
// NAME.h5.partial: it is written whole as NAME.h5.ckpt.partial and renamed over the old
// one, so a SIGKILL at any moment leaves the previous checkpoint intact, whatever state
// the live file is in. It also carries the run's metadata and the curve up to its
// iteration, which is all `train --resume` needs to rebuild the live file.
#pragma once

#include <filesystem>

#include "core/algorithm.h"
#include "core/io/location.h"
#include "core/results/run_metadata.h"
#include "core/train/train_curve.h"
#include "core/train/trainer.h"

namespace uavmarl {

// NAME.h5 -> NAME.h5.ckpt
std::filesystem::path checkpoint_path_for(const std::filesystem::path& result_path);

// Writes GROUP (train/checkpoint): the learner at its root, then sampler/ and loop/.
void write_checkpoint_group(h5::Location group, const Algorithm& algorithm,
                            const TrainProgress& progress);
// Restores what write_checkpoint_group wrote into ALGORITHM (built from the same
// configuration) and PROGRESS.
void read_checkpoint_group(h5::Location group, Algorithm& algorithm, TrainProgress& progress);

// Replaces PATH atomically with the metadata, the curve and the checkpoint group.
void save_checkpoint_file(const std::filesystem::path& path, const RunMetadata& metadata,
                          const TrainCurve& curve, const Algorithm& algorithm,
                          const TrainProgress& progress);

}  // namespace uavmarl
