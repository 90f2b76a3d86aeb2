// Private to shepherd_report: the names the figures and the page show, and the paper's 3 x 3
// grid order (rows: missions, columns: sheep kinds).
#pragma once

#include <string>
#include <vector>

#include "shepherd/common/scenario.h"

namespace shepherd::experiment {

// A method's label ("R-Walk", ...) when it is one of the paper's four, else the name itself.
std::string DisplayLabel(const std::string& method);
// A method's colours: its line in the curves (convergence, budget sweep) and its box in the
// box plots (the grey levels of the paper's Fig. 2); methods that are not the paper's four get
// colours of their own.
struct MethodPaint {
  std::string line;
  std::string box;
};
MethodPaint PaintOf(const std::string& method);

std::string MissionTitle(shepherd::Mission m);   // "Aggregation", ...
std::string SheepTitle(shepherd::SheepKind s);   // "C1 Attraction", ...
// What the y axis of a mission's row shows: the score (box-plots) or the cost (convergence).
std::string MeasureName(shepherd::Mission m, bool cost);

// `text` in lines of at most `width` points at `font_pt`, broken at spaces (a word longer than
// a line stays whole). Widths are estimated (0.55 em a character, about a sans-serif's mean).
std::vector<std::string> WrapText(const std::string& text, double width, double font_pt);

const std::vector<shepherd::Mission>& Missions();      // grid rows, top to bottom
const std::vector<shepherd::SheepKind>& SheepKinds();  // grid columns, left to right

}  // namespace shepherd::experiment
