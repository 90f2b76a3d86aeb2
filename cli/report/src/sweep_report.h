// Private to shepherd_report: the budget sweep's numbers as text (a section of summary.txt),
// as sweep.csv (17 significant digits) and as the report page's table.
#pragma once

#include <string>
#include <vector>

#include "shepherd/report/sweep.h"

namespace shepherd::experiment {

std::string SweepText(const std::vector<SweepScenario>& sweep);
std::string SweepCsv(const std::vector<SweepScenario>& sweep);
std::string SweepHtmlTable(const std::vector<SweepScenario>& sweep);

}  // namespace shepherd::experiment
