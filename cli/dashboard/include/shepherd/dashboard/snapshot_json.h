// A board's snapshot as the one JSON object the page reads (each server-sent event and
// GET /api/state): numbers as JSON numbers, ids as numbers (below 2^53), enum values by their
// proto names (JOB_RUNNING, METHOD_PISTACCHIO), a missing best cost as null.
#pragma once

#include <string>

#include "shepherd/dashboard/board.h"

namespace shepherd::dashboard {

std::string SnapshotJson(const Snapshot& snapshot);

// `text` as a JSON string literal (quotes included).
std::string JsonString(const std::string& text);

}  // namespace shepherd::dashboard
