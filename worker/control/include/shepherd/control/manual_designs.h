// The hand-made designs (SPEC 7, "Manual"): one state machine per scenario, kept as
// configs/manual/<scenario>.fsm and compiled into the library.
//
// File format: lines starting with '#' are comments (the first says the design's idea); the
// other lines, joined by spaces, are the FSM string.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "shepherd/common/scenario.h"

namespace shepherd::control {

struct ManualDesign {
  std::string scenario;    // e.g. "herding-c2"
  std::string fsm_string;  // canonical (PrintFsm of the parsed file)
  std::string idea;        // the comment lines, '#' removed, joined by spaces
};

// Parses a design file's text. Error: the FSM string's error.
absl::StatusOr<ManualDesign> ParseManualDesignText(std::string_view scenario,
                                                   std::string_view text);

// The design of `scenario`. Error: NotFound if the build has none for it.
absl::StatusOr<ManualDesign> ManualDesignFor(const shepherd::Scenario& scenario);

// Every compiled-in design, sorted by scenario name.
std::vector<ManualDesign> AllManualDesigns();

// Removes '#' comment lines and joins the rest by spaces (FSM strings and genomes kept in
// files may carry comments).
std::string StripCommentLines(std::string_view text);

}  // namespace shepherd::control
