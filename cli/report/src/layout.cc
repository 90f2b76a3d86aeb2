#include "layout.h"

#include <algorithm>

#include "shepherd/report/method.h"

namespace shepherd::experiment {

std::string DisplayLabel(const std::string& method) {
  auto m = ParseMethod(method);
  return m.ok() ? MethodLabel(*m) : method;
}

std::string MissionTitle(shepherd::Mission m) {
  switch (m) {
    case shepherd::Mission::kAggregation: return "Aggregation";
    case shepherd::Mission::kDispersion: return "Dispersion";
    case shepherd::Mission::kHerding: break;
  }
  return "Herding";
}

std::string MeasureName(shepherd::Mission m, bool cost) {
  switch (m) {
    case shepherd::Mission::kAggregation: return "F1 (m), lower is better";
    case shepherd::Mission::kDispersion: return cost ? "cost -F1 (m), lower is better" : "F1 (m), higher is better";
    case shepherd::Mission::kHerding: break;
  }
  return "F2 (sheep outside), lower is better";
}

std::string SheepTitle(shepherd::SheepKind s) {
  switch (s) {
    case shepherd::SheepKind::kAttraction: return "C1 Attraction";
    case shepherd::SheepKind::kRepulsion: return "C2 Repulsion";
    case shepherd::SheepKind::kAttractionRepulsion: break;
  }
  return "C3 Attraction & Repulsion";
}

const std::vector<shepherd::Mission>& Missions() {
  static const std::vector<shepherd::Mission> m = {shepherd::Mission::kAggregation, shepherd::Mission::kDispersion,
                                              shepherd::Mission::kHerding};
  return m;
}
const std::vector<shepherd::SheepKind>& SheepKinds() {
  static const std::vector<shepherd::SheepKind> s = {shepherd::SheepKind::kAttraction, shepherd::SheepKind::kRepulsion,
                                                shepherd::SheepKind::kAttractionRepulsion};
  return s;
}

std::vector<std::string> WrapText(const std::string& text, double width, double font_pt) {
  const size_t per_line = std::max<size_t>(1, static_cast<size_t>(width / (0.55 * font_pt)));
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  while (i < text.size()) {
    size_t end = text.find(' ', i);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(i, end - i);
    if (!line.empty() && line.size() + 1 + word.size() > per_line) {
      lines.push_back(line);
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
    i = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

MethodPaint PaintOf(const std::string& method) {
  auto m = ParseMethod(method);
  if (!m.ok()) return {"#7a3fb0", "#c8d8f0"};
  switch (*m) {
    case Method::kRWalk: return {"#7a3fb0", "#404040"};
    case Method::kManual: return {"#2a9d3a", "#a6a6a6"};
    case Method::kEvoCmy: return {"#d0451b", "#808080"};
    case Method::kPistacchio: break;
  }
  return {"#1f5fbf", "#ffffff"};
}

}  // namespace shepherd::experiment
