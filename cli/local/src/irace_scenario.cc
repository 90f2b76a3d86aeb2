#include "shepherd/local/irace_scenario.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "shepherd/common/bounded_file.h"

namespace shepherd::local {
namespace {

namespace fs = std::filesystem;

enum class Kind { kPath, kInteger, kIgnored };

// The settings read, with what their value must be; every other name is refused.
const std::map<std::string, Kind>& Settings() {
  static const std::map<std::string, Kind> settings = {
      {"parameterFile", Kind::kPath},     {"trainInstancesFile", Kind::kPath},
      {"trainInstancesDir", Kind::kPath}, {"targetRunner", Kind::kPath},
      {"execDir", Kind::kPath},           {"maxExperiments", Kind::kInteger},
      {"seed", Kind::kInteger},           {"parallel", Kind::kInteger},
      {"logFile", Kind::kIgnored},        {"debugLevel", Kind::kIgnored},
      {"quiet", Kind::kIgnored},
  };
  return settings;
}

std::string Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

// The line without its comment: '#' outside quotes starts one.
std::string_view WithoutComment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

struct Value {
  enum { kString, kInteger, kOther } type = kOther;
  std::string text;
  std::int64_t integer = 0;
};

bool ParseValue(const std::string& raw, Value* out) {
  if (raw.size() >= 2 && (raw.front() == '"' || raw.front() == '\'') && raw.back() == raw.front()) {
    out->type = Value::kString;
    for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 2 < raw.size()) ++i;
      out->text.push_back(raw[i]);
    }
    return true;
  }
  std::string number = raw;
  if (!number.empty() && number.back() == 'L') number.pop_back();  // R's integer literal
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), out->integer);
  if (ec == std::errc() && end == number.data() + number.size() && !number.empty()) {
    out->type = Value::kInteger;
    return true;
  }
  if (raw == "TRUE" || raw == "FALSE" || raw == "NA" || raw == "NULL") {
    out->type = Value::kOther;
    out->text = raw;
    return true;
  }
  return false;
}

// irace's path_rel2abs for a path set in the scenario file: relative to the file's folder.
std::string Resolve(const std::string& path, const fs::path& base) {
  if (path.empty()) return path;
  fs::path p = path;
  if (!path.empty() && path[0] == '~') {
    const char* home = std::getenv("HOME");
    if (home != nullptr) p = fs::path(home) / path.substr(path.size() > 1 && path[1] == '/' ? 2 : 1);
  }
  if (p.is_relative()) p = base / p;
  return p.lexically_normal().string();
}

}  // namespace

absl::StatusOr<IraceScenario> ReadIraceScenario(const std::string& path) {
  auto text = ReadBoundedFile(path, "--scenario");
  if (!text.ok()) return text.status();
  std::istringstream in(*text);
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  IraceScenario s;
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat(path, ":", number, ": ", why));
  };
  while (std::getline(in, line)) {
    ++number;
    const std::string text = Trim(WithoutComment(line));
    if (text.empty()) continue;
    std::size_t op = text.find("<-");
    std::size_t op_len = 2;
    const std::size_t eq = text.find('=');
    if (eq != std::string::npos && (op == std::string::npos || eq < op)) {
      op = eq;
      op_len = 1;
    }
    if (op == std::string::npos) return fail(absl::StrCat("not a setting: '", text, "'"));
    const std::string name = Trim(std::string_view(text).substr(0, op));
    const std::string raw = Trim(std::string_view(text).substr(op + op_len));
    if (name.empty()) return fail(absl::StrCat("not a setting: '", text, "'"));
    if (name[0] == '.') continue;  // the user's own variable (irace ignores these too)
    auto setting = Settings().find(name);
    if (setting == Settings().end()) {
      std::vector<std::string> known;
      for (const auto& [k, kind] : Settings()) known.push_back(k);
      return fail(absl::StrCat("'", name,
                               "' is not supported by shepherd tune, which runs irace 3.5's "
                               "defaults (it reads: ",
                               absl::StrJoin(known, ", "), ")"));
    }
    Value v;
    if (!ParseValue(raw, &v)) {
      return fail(absl::StrCat(name, ": cannot read the value '", raw,
                               "' (a quoted string, an integer, TRUE or FALSE)"));
    }
    if (setting->second == Kind::kIgnored) continue;
    if (setting->second == Kind::kPath) {
      if (v.type != Value::kString) return fail(absl::StrCat(name, ": must be a quoted path"));
      const std::string resolved = Resolve(v.text, base);
      if (name == "parameterFile") s.parameter_file = resolved;
      if (name == "trainInstancesFile") s.train_instances_file = resolved;
      if (name == "trainInstancesDir") s.train_instances_dir = resolved;
      if (name == "targetRunner") s.target_runner = resolved;
      if (name == "execDir") s.exec_dir = resolved;
      continue;
    }
    if (v.type != Value::kInteger || v.integer < (name == "seed" ? 0 : 1)) {
      return fail(absl::StrCat(name, ": must be ", name == "seed" ? "a non-negative" : "a positive",
                               " integer, not '", raw, "'"));
    }
    if (name == "maxExperiments") s.max_experiments = v.integer;
    if (name == "seed") s.seed = static_cast<std::uint64_t>(v.integer);
    if (name == "parallel") s.parallel = static_cast<int>(v.integer);
  }
  return s;
}

absl::StatusOr<std::vector<std::string>> ReadIraceInstances(const IraceScenario& s) {
  std::vector<std::string> out;
  if (!s.train_instances_file.empty()) {
    auto text = ReadBoundedFile(s.train_instances_file, "trainInstancesFile");
    if (!text.ok()) return text.status();
    std::istringstream in(*text);
    std::string line;
    while (std::getline(in, line)) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      const auto first = line.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      line.erase(0, first);
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      out.push_back(s.train_instances_dir.empty() ? line
                                                  : absl::StrCat(s.train_instances_dir, "/", line));
    }
    if (out.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "trainInstancesFile: no instance in '", s.train_instances_file,
          "' (blank lines and comments starting with '#' are skipped)"));
    }
    return out;
  }
  if (s.train_instances_dir.empty()) {
    return absl::InvalidArgumentError(
        "no instances: the scenario sets neither trainInstancesFile nor trainInstancesDir");
  }
  std::error_code ec;
  for (fs::recursive_directory_iterator it(s.train_instances_dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->is_regular_file()) out.push_back(it->path().string());
  }
  if (ec) {
    return absl::InvalidArgumentError(absl::StrCat("trainInstancesDir: cannot read '",
                                                   s.train_instances_dir, "': ", ec.message()));
  }
  if (out.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("trainInstancesDir: no instance file in '", s.train_instances_dir, "'"));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace shepherd::local
