#pragma once

// Aligning a parsed stream onto its trial's frame timeline (internal to
// engine/study; docs/FORMAT.md, "Frame timeline and alignment"): the table holds
// the stream's rows in canonical column order (study_files.h), column 0 the
// time; each frame takes the bracketing samples' linear interpolation
// (slerp for orientations), booleans the earlier sample's. Quaternions are
// normalized and directions of valid gaze must not be zero; bad values throw
// InputError at their file, line and column.

#include "engine/study/csv_cells.h"
#include "engine/study/study.h"

namespace intentscope::study::detail {

void AlignGaze(CsvTable& table, Trial& trial);
void AlignHead(CsvTable& table, Trial& trial);
void AlignHands(CsvTable& table, Trial& trial);
void AlignObjects(CsvTable& table, Trial& trial);

}  // namespace intentscope::study::detail
