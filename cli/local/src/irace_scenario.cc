#include "shepherd/local/irace_scenario.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "irace_settings.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/irace/expression.h"

namespace shepherd::local {
namespace {

namespace fs = std::filesystem;

std::string Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

struct Value {
  enum { kString, kInteger, kReal, kOther } type = kOther;
  std::string text;
  std::int64_t integer = 0;
  double real = 0.0;  // kInteger and kReal; TRUE and FALSE are 1 and 0 (irace's logicals)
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
    out->real = static_cast<double>(out->integer);
    return true;
  }
  const auto [rend, rec] = std::from_chars(raw.data(), raw.data() + raw.size(), out->real);
  if (rec == std::errc() && rend == raw.data() + raw.size() && !raw.empty()) {
    out->type = Value::kReal;
    return true;
  }
  if (raw == "TRUE" || raw == "FALSE" || raw == "T" || raw == "F") {
    out->type = Value::kInteger;
    out->integer = raw[0] == 'T' ? 1 : 0;
    out->real = static_cast<double>(out->integer);
    return true;
  }
  if (raw == "NA" || raw == "NULL") {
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

// Whether `v` is irace's default `irace_default` (R code): the same string, or the same number.
bool IsDefault(const Value& v, std::string_view irace_default) {
  Value d;
  if (!ParseValue(std::string(irace_default), &d)) return false;
  if (d.type == Value::kString || v.type == Value::kString) {
    return d.type == v.type && d.text == v.text;
  }
  if (d.type == Value::kOther || v.type == Value::kOther) return d.type == v.type && d.text == v.text;
  return d.real == v.real;
}

// Stores a read setting in `s`.
void Store(const std::string& name, const Value& v, const std::string& resolved, IraceScenario* s) {
  const int i = static_cast<int>(v.integer);
  if (name == "parameterFile") s->parameter_file = resolved;
  if (name == "trainInstancesFile") s->train_instances_file = resolved;
  if (name == "trainInstancesDir") s->train_instances_dir = resolved;
  if (name == "testInstancesFile") s->test_instances_file = resolved;
  if (name == "testInstancesDir") s->test_instances_dir = resolved;
  if (name == "targetRunner") s->target_runner = resolved;
  if (name == "execDir") s->exec_dir = resolved;
  if (name == "logFile") s->log_file = resolved;
  if (name == "configurationsFile") s->configurations_file = resolved;
  if (name == "forbiddenFile") s->forbidden_file = resolved;
  if (name == "maxExperiments") s->max_experiments = v.integer;
  if (name == "seed") s->seed = static_cast<std::uint64_t>(v.integer);
  if (name == "parallel") s->parallel = i;
  if (name == "digits") s->digits = i;
  if (name == "firstTest") s->first_test = i;
  if (name == "eachTest") s->each_test = i;
  if (name == "testNbElites") s->test_nb_elites = i;
  if (name == "mu") s->mu = i;
  if (name == "minNbSurvival") s->min_survivors = i;
  if (name == "nbIterations") s->nb_iterations = i;
  if (name == "elitistNewInstances") s->elitist_new_instances = i;
  if (name == "confidence") s->confidence = v.real;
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
    const std::string text = Trim(WithoutRComment(line));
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
    const IraceSetting* setting = FindIraceSetting(name);
    if (setting == nullptr) {
      return fail(absl::StrCat("'", name, "' is not an irace 3.5 scenario setting"));
    }
    Value v;
    if (!ParseValue(raw, &v)) {
      return fail(absl::StrCat(name, ": cannot read the value '", raw,
                               "' (a quoted string, a number, TRUE or FALSE)"));
    }
    switch (setting->use) {
      case SettingUse::kAny:
        continue;
      case SettingUse::kDefault:
        if (IsDefault(v, setting->irace_default)) continue;
        return fail(absl::StrCat("'", name,
                                 "' is not supported by shepherd tune, which runs irace 3.5's "
                                 "algorithm with ", name, " = ", std::string(setting->irace_default)));
      case SettingUse::kPath:
        if (v.type != Value::kString) return fail(absl::StrCat(name, ": must be a quoted path"));
        Store(name, v, Resolve(v.text, base), &s);
        continue;
      case SettingUse::kInteger:
        if (v.type != Value::kInteger || v.integer < setting->min) {
          return fail(absl::StrCat(name, ": must be ",
                                   setting->min > 0 ? "a positive" : "a non-negative",
                                   " integer, not '", raw, "'"));
        }
        Store(name, v, "", &s);
        continue;
      case SettingUse::kReal:
        if ((v.type != Value::kReal && v.type != Value::kInteger) || !(v.real > 0 && v.real < 1)) {
          return fail(absl::StrCat(name, ": must be a number in (0, 1), not '", raw, "'"));
        }
        Store(name, v, "", &s);
        continue;
    }
  }
  return s;
}

namespace {

// The instances listed in `file` (prefixed "dir/" when dir is set), else every regular file
// under `dir`, sorted; `what` names the settings in errors ("train", "test").
absl::StatusOr<std::vector<std::string>> ReadInstances(const std::string& file, const std::string& dir,
                                                       const std::string& what) {
  std::vector<std::string> out;
  if (!file.empty()) {
    auto text = ReadBoundedFile(file, what + "InstancesFile");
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
      out.push_back(dir.empty() ? line
                                                  : absl::StrCat(dir, "/", line));
    }
    if (out.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          what + "InstancesFile: no instance in '", file,
          "' (blank lines and comments starting with '#' are skipped)"));
    }
    return out;
  }
  if (dir.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("no instances: the scenario sets neither ", what, "InstancesFile nor ", what, "InstancesDir"));
  }
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->is_regular_file()) out.push_back(it->path().string());
  }
  if (ec) {
    return absl::InvalidArgumentError(absl::StrCat(what + "InstancesDir: cannot read '",
                                                   dir, "': ", ec.message()));
  }
  if (out.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(what + "InstancesDir: no instance file in '", dir, "'"));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

absl::StatusOr<std::vector<std::string>> ReadIraceInstances(const IraceScenario& s) {
  return ReadInstances(s.train_instances_file, s.train_instances_dir, "train");
}

absl::StatusOr<std::vector<std::string>> ReadIraceTestInstances(const IraceScenario& s) {
  if (s.test_instances_file.empty() && s.test_instances_dir.empty()) return std::vector<std::string>{};
  return ReadInstances(s.test_instances_file, s.test_instances_dir, "test");
}

}  // namespace shepherd::local
