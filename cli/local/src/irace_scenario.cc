#include "shepherd/local/irace_scenario.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "shepherd/local/irace_settings.h"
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
  if (name == "targetRunnerLauncher") s->target_runner_launcher = resolved;
  if (name == "targetRunnerLauncherArgs") s->target_runner_launcher_args = v.text;
  if (name == "execDir") s->exec_dir = resolved;
  if (name == "logFile") s->log_file = resolved;
  if (name == "recoveryFile") s->recovery_file = resolved;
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
  if (name == "elitistLimit") s->elitist_limit = i;
  if (name == "nbConfigurations") s->nb_configurations = i;
  if (name == "targetRunnerRetries") s->target_runner_retries = i;
  if (name == "confidence") s->confidence = v.real;
  if (name == "softRestartThreshold") s->soft_restart_threshold = v.real;
  if (name == "deterministic") s->deterministic = i != 0;
  if (name == "softRestart") s->soft_restart = i != 0;
  if (name == "sampleInstances") s->sample_instances = i != 0;
}

// Checks `raw` (R code) as the value of `setting` and stores it, paths relative to `base`.
// Errors name the setting only (the caller says where it was given).
absl::Status Apply(const IraceSetting& setting, const std::string& raw, const fs::path& base,
                   IraceScenario* s) {
  const std::string name(setting.name);
  auto fail = [](const std::string& why) { return absl::InvalidArgumentError(why); };
  Value v;
  if (!ParseValue(raw, &v)) {
    return fail(absl::StrCat(name, ": cannot read the value '", raw,
                             "' (a quoted string, a number, TRUE or FALSE)"));
  }
  const bool path = setting.use == SettingUse::kPath || setting.use == SettingUse::kExecPath ||
                    setting.use == SettingUse::kText;
  if (!path && v.type != Value::kInteger && v.type != Value::kReal &&
      IsDefault(v, setting.irace_default)) {
    return absl::OkStatus();  // NA or "": irace's default (seed = NA: drawn at random)
  }
  switch (setting.use) {
    case SettingUse::kAny:
      return absl::OkStatus();
    case SettingUse::kDefault:
      if (IsDefault(v, setting.irace_default)) return absl::OkStatus();
      return fail(absl::StrCat("'", name,
                               "' is not supported by shepherd tune, which runs irace 3.5's "
                               "algorithm with ", name, " = ", std::string(setting.irace_default)));
    case SettingUse::kText:
      if (v.type != Value::kString) return fail(absl::StrCat(name, ": must be a quoted string"));
      Store(name, v, "", s);
      return absl::OkStatus();
    case SettingUse::kPath:
    case SettingUse::kExecPath:
      if (v.type != Value::kString) return fail(absl::StrCat(name, ": must be a quoted path"));
      Store(name, v, setting.use == SettingUse::kPath ? Resolve(v.text, base) : v.text, s);
      return absl::OkStatus();
    case SettingUse::kInteger:
      if (v.type != Value::kInteger || v.integer < setting.min || v.integer > 2147483647) {
        return fail(absl::StrCat(name, ": must be ", setting.min > 0 ? "a positive" : "a non-negative",
                                 " integer, not '", raw, "'"));
      }
      Store(name, v, "", s);
      return absl::OkStatus();
    case SettingUse::kBool:
      if (v.type != Value::kInteger || (v.integer != 0 && v.integer != 1)) {
        return fail(absl::StrCat(name, ": must be either 0 or 1 (FALSE or TRUE), not '", raw, "'"));
      }
      Store(name, v, "", s);
      return absl::OkStatus();
    case SettingUse::kReal:
    case SettingUse::kUnit: {
      const bool open = setting.use == SettingUse::kReal;
      const bool number = v.type == Value::kReal || v.type == Value::kInteger;
      if (!number || (open ? !(v.real > 0 && v.real < 1) : !(v.real >= 0 && v.real <= 1))) {
        return fail(absl::StrCat(name, ": must be a number in ", open ? "(0, 1)" : "[0, 1]",
                                 ", not '", raw, "'"));
      }
      Store(name, v, "", s);
      return absl::OkStatus();
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ReadIraceScenarioFile(const std::string& path, IraceScenario* s) {
  auto text = ReadBoundedFile(path, "--scenario");
  if (!text.ok()) return text.status();
  std::istringstream in(*text);
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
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
    if (absl::Status applied = Apply(*setting, raw, base, s); !applied.ok()) {
      return fail(std::string(applied.message()));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<IraceScenario> ReadIraceScenario(const std::string& path) {
  IraceScenario s;
  if (absl::Status read = ReadIraceScenarioFile(path, &s); !read.ok()) return read;
  return s;
}

absl::Status SetIraceSetting(const std::string& name, const std::string& value, IraceScenario* s) {
  const IraceSetting* setting = FindIraceSetting(name);
  if (setting == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat("'", name, "' is not an irace 3.5 setting"));
  }
  // The command line's text as the R value a scenario file would hold: strings quoted.
  const bool text = setting->use == SettingUse::kPath || setting->use == SettingUse::kExecPath ||
                    setting->use == SettingUse::kText ||
                    (setting->use == SettingUse::kDefault && setting->irace_default.starts_with('"'));
  std::string raw = value;
  if (text) {
    raw = "\"";
    for (char c : value) {
      if (c == '"' || c == '\\') raw += '\\';
      raw += c;
    }
    raw += '"';
  }
  const std::string flag = setting->flag.empty() ? name : std::string(setting->flag);
  if (absl::Status applied = Apply(*setting, raw, fs::current_path(), s); !applied.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(flag, ": ", applied.message()));
  }
  return absl::OkStatus();
}

std::string IraceLogPath(const IraceScenario& s) {
  if (s.log_file.empty()) return "";
  std::string path = Resolve(s.log_file, fs::absolute(s.exec_dir.empty() ? "." : s.exec_dir));
  const std::string rdata = ".Rdata";
  if (path.size() > rdata.size() && path.ends_with(rdata)) {
    path.replace(path.size() - rdata.size(), rdata.size(), ".csv");
  }
  return path;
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
