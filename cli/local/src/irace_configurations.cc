#include "shepherd/local/irace_configurations.h"

#include <charconv>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"

namespace shepherd::local {
namespace {

// The fields of a line: blank-separated, "..." or '...' quoted; empty after a '#'.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"' || c == '\'') {
      const std::size_t end = line.find(c, i + 1);
      out.push_back(line.substr(i + 1, (end == std::string::npos ? line.size() : end) - i - 1));
      i = end == std::string::npos ? line.size() : end + 1;
    } else {
      const std::size_t end = line.find_first_of(" \t\r#", i);
      out.push_back(line.substr(i, (end == std::string::npos ? line.size() : end) - i));
      i = end == std::string::npos ? line.size() : end;
    }
  }
  return out;
}

}  // namespace

absl::StatusOr<std::vector<std::string>> ReadIraceConfigurations(const std::string& path,
                                                                 const ParameterSpace& space) {
  auto text = ReadBoundedFile(path, "configurationsFile");
  if (!text.ok()) return text.status();
  std::istringstream in(*text);
  std::vector<int> columns;  // parameter index of each column
  std::vector<std::string> out;
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(path, ":", number, ": ", why));
  };
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = Fields(line);
    if (fields.empty()) continue;
    if (columns.empty()) {
      for (const std::string& name : fields) {
        const int i = space.IndexOf(name);
        if (i < 0) return fail(absl::StrCat("'", name, "' is not a parameter of the parameters file"));
        columns.push_back(i);
      }
      continue;
    }
    if (fields.size() != columns.size()) {
      return fail(absl::StrCat(fields.size(), " values for ", columns.size(), " parameters"));
    }
    Configuration config(space.size(), kInactive);
    for (int i = 0; i < space.size(); ++i) {
      const Parameter& p = space.parameters()[i];
      if (p.fixed && !p.values.empty()) config[i] = 0;
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const int i = columns[k];
      const Parameter& p = space.parameters()[i];
      const std::string& v = fields[k];
      if (v == "NA") continue;
      if (p.type == ParameterType::kCategorical || p.type == ParameterType::kOrdinal) {
        int index = -1;
        for (std::size_t j = 0; j < p.values.size(); ++j) {
          if (p.values[j] == v) index = static_cast<int>(j);
        }
        if (index < 0) return fail(absl::StrCat(p.name, ": '", v, "' is not one of its values"));
        config[i] = index;
      } else {
        double x = 0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || end != v.data() + v.size()) {
          return fail(absl::StrCat(p.name, ": '", v, "' is not a number"));
        }
        config[i] = space.Round(i, x);
      }
    }
    if (absl::Status valid = space.Validate(config); !valid.ok()) return fail(std::string(valid.message()));
    out.push_back(space.ToCommandLine(config));
  }
  if (out.empty()) return absl::InvalidArgumentError(absl::StrCat(path, ": no configuration"));
  return out;
}

}  // namespace shepherd::local
