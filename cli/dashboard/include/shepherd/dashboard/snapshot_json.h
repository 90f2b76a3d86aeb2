// A board's snapshot as the one JSON object the page reads (each server-sent event and
// GET /api/state), in the one JSON convention of every `--json` (shepherd/json/json.h,
// docs/service.md "JSON output"): numbers as JSON numbers (64-bit ones exactly; ids are below
// 2^53), doubles shortest round-trip, enum values by their proto names (JOB_QUEUED,
// JOB_RUNNING, METHOD_PISTACCHIO), a missing best cost as null.
#pragma once

#include <string>

#include "shepherd/dashboard/board.h"

namespace shepherd::dashboard {

std::string SnapshotJson(const Snapshot& snapshot);

}  // namespace shepherd::dashboard
