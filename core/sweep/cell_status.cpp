#include "core/sweep/cell_status.h"

#include <system_error>

#include "core/error.h"
#include "core/io/attribute.h"
#include "core/io/file.h"
#include "core/run/train_job.h"
#include "core/sweep/config_difference.h"
#include "core/train/checkpoint_file.h"

namespace uavmarl::sweep {
namespace {

namespace fs = std::filesystem;

bool file_exists(const fs::path& path) {
  std::error_code error;
  return fs::exists(path, error);
}

// The `config` attribute of PATH; throws UsageError if PATH is not a readable result.
std::string stored_config(const fs::path& path) {
  try {
    const h5::File file = h5::File::open_read_only(path);
    return h5::read_string_attr(file, "config");
  } catch (const RunError& error) {
    throw UsageError("'" + path.string() + "' is in the sweep's folder but is not a readable " +
                     "result file (" + error.what() + "); move it away or pass --overwrite");
  }
}

void check_config(const SweepCell& cell, const fs::path& path) {
  const auto difference = stored_difference(stored_config(path), cell.config, path.string());
  if (difference) throw UsageError(mismatch_message(path.string(), *difference));
}

}  // namespace

CellStatus read_cell_status(const SweepCell& cell) {
  CellStatus status;
  if (file_exists(cell.path)) {
    check_config(cell, cell.path);
    status.state = CellState::kDone;
    return status;
  }
  if (cell.kind != CellKind::kLearning) return status;
  // An unreadable checkpoint (-1) is no progress: the cell starts again.
  const int64_t iteration = checkpoint_iteration(cell.path);
  if (iteration < 0) return status;
  check_config(cell, checkpoint_path_for(cell.path));
  status.state = CellState::kResumable;
  status.iteration = iteration;
  return status;
}

std::string describe(const CellStatus& status) {
  if (status.state == CellState::kResumable) {
    return "resumable at iteration " + std::to_string(status.iteration);
  }
  return state_name(status.state);
}

std::string state_name(CellState state) {
  switch (state) {
    case CellState::kDone:
      return "done";
    case CellState::kResumable:
      return "resumable";
    case CellState::kTodo:
      return "todo";
  }
  return "todo";
}

}  // namespace uavmarl::sweep
