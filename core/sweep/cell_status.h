// Where a cell stands, read from its files in the sweep's folder: done (NAME.h5 exists),
// resumable (a learning cell's NAME.h5.ckpt from an interrupted run), or todo. Both
// files must hold this cell's configuration: anything else is a folder of another sweep,
// refused before any cell runs so that nothing is mixed or lost.
#pragma once

#include <cstdint>
#include <string>

#include "core/sweep/cell.h"

namespace uavmarl::sweep {

enum class CellState { kDone, kResumable, kTodo };

struct CellStatus {
  CellState state = CellState::kTodo;
  int64_t iteration = -1;  // resumable: the checkpoint's iteration
};

// Throws UsageError (mismatch_message) when NAME.h5 or NAME.h5.ckpt holds another
// configuration, or when NAME.h5 cannot be read as a result file.
CellStatus read_cell_status(const SweepCell& cell);

// "done", "resumable at iteration 4", "todo".
std::string describe(const CellStatus& status);
// "done", "resumable", "todo": the summary's status column.
std::string state_name(CellState state);

}  // namespace uavmarl::sweep
