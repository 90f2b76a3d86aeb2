#include "shepherd/control/fsm_string.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "shepherd/common/exact_double.h"

namespace shepherd::control {
namespace {

absl::Status FieldError(std::string_view field, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("FSM string: ", std::string(field), ": ", what));
}

// A switch name split into its kind and indexes: "n2x1" -> {"nx", 2, 1}.
struct FieldName {
  std::string kind;  // nstates s rwm ang clr cle vel n nx cx px lx
  int state = -1;
  int transition = -1;
};

std::optional<FieldName> SplitName(std::string_view name) {
  if (name == "nstates") return FieldName{"nstates", -1, -1};
  size_t i = 0;
  while (i < name.size() && std::islower(static_cast<unsigned char>(name[i]))) ++i;
  const std::string prefix(name.substr(0, i));
  auto read_index = [&](int* out) {
    const size_t start = i;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i == start || i - start > 3) return false;
    if (i - start > 1 && name[start] == '0') return false;  // no leading zeros: "s01"
    *out = std::atoi(std::string(name.substr(start, i - start)).c_str());
    return true;
  };
  FieldName f;
  if (!read_index(&f.state)) return std::nullopt;
  if (i == name.size()) {
    static const std::set<std::string> kStateFields = {"s", "rwm", "ang", "clr", "cle", "vel",
                                                       "n"};
    if (!kStateFields.contains(prefix)) return std::nullopt;
    f.kind = prefix;
    return f;
  }
  if (name[i] != 'x') return std::nullopt;
  ++i;
  if (!read_index(&f.transition) || i != name.size()) return std::nullopt;
  if (prefix != "n" && prefix != "c" && prefix != "p" && prefix != "l") return std::nullopt;
  f.kind = prefix + "x";
  return f;
}

bool IsNumberText(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E')) {
      return false;
    }
  }
  return true;
}

// Strict integer: optional '-', digits.
bool ParseInt(std::string_view s, int* out) {
  size_t i = s.size() > 0 && s[0] == '-' ? 1 : 0;
  if (i == s.size() || s.size() > 6) return false;
  for (size_t k = i; k < s.size(); ++k) {
    if (!std::isdigit(static_cast<unsigned char>(s[k]))) return false;
  }
  *out = std::atoi(std::string(s).c_str());
  return true;
}

bool ParseReal(std::string_view s, double* out) {
  if (!IsNumberText(s)) return false;
  const std::string text(s);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

class Fields {
 public:
  absl::Status Read(std::string_view text) {
    std::vector<std::string_view> words;
    size_t pos = 0;
    while (pos < text.size()) {
      while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
      const size_t start = pos;
      while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
      if (pos > start) words.push_back(text.substr(start, pos - start));
    }
    if (words.empty()) return absl::InvalidArgumentError("FSM string: empty");
    for (size_t k = 0; k < words.size(); k += 2) {
      const std::string_view sw = words[k];
      if (sw.size() < 3 || sw.substr(0, 2) != "--") {
        return absl::InvalidArgumentError(
            absl::StrCat("FSM string: expected a switch (--name), got '", std::string(sw), "'"));
      }
      if (k + 1 >= words.size() || words[k + 1].substr(0, 2) == "--") {
        return FieldError(sw, "has no value");
      }
      const std::string name(sw.substr(2));
      if (!SplitName(name)) return FieldError(sw, "unknown field");
      if (!values_.emplace(name, std::string(words[k + 1])).second) {
        return FieldError(sw, "given twice");
      }
    }
    return absl::OkStatus();
  }

  bool Has(const std::string& name) const { return values_.contains(name); }

  // Takes an integer field that must be present and in [lo, hi] (or in `allowed` if given).
  absl::Status TakeInt(const std::string& name, int lo, int hi, int* out,
                       const std::set<int>* allowed = nullptr) {
    auto it = values_.find(name);
    if (it == values_.end()) return FieldError("--" + name, "missing");
    const std::string value = it->second;
    values_.erase(it);
    if (!ParseInt(value, out)) return FieldError("--" + name, "'" + value + "' is not an integer");
    if (allowed != nullptr) {
      if (!allowed->contains(*out)) {
        std::string list;
        for (int a : *allowed) absl::StrAppend(&list, list.empty() ? "" : ", ", a);
        return FieldError("--" + name, absl::StrCat(value, " is not one of ", list));
      }
    } else if (*out < lo || *out > hi) {
      return FieldError("--" + name, absl::StrCat(value, " is out of range ", lo, "..", hi));
    }
    return absl::OkStatus();
  }

  absl::Status TakeReal(const std::string& name, double lo, double hi, double* out) {
    auto it = values_.find(name);
    if (it == values_.end()) return FieldError("--" + name, "missing");
    const std::string value = it->second;
    values_.erase(it);
    if (!ParseReal(value, out)) return FieldError("--" + name, "'" + value + "' is not a number");
    if (!(*out >= lo && *out <= hi)) {
      return FieldError("--" + name, absl::StrCat(value, " is out of range [",
                                                  ExactDecimal(lo), ", ",
                                                  ExactDecimal(hi), "]"));
    }
    if (*out == 0.0) *out = 0.0;  // "-0" reads as 0
    return absl::OkStatus();
  }

  // A field that must not be there because `why`.
  absl::Status Forbid(const std::string& name, const std::string& why) const {
    if (Has(name)) return FieldError("--" + name, "not allowed: " + why);
    return absl::OkStatus();
  }

  void Drop(const std::string& name) { values_.erase(name); }

  // Error for the first field left over (beyond the states or transitions declared).
  absl::Status CheckNoneLeft(int nstates, const std::vector<int>& ntransitions) const {
    if (values_.empty()) return absl::OkStatus();
    const std::string& name = values_.begin()->first;
    const FieldName f = *SplitName(name);
    if (f.state >= nstates) {
      return FieldError("--" + name, absl::StrCat("state ", f.state, " does not exist (--nstates ",
                                                  nstates, ")"));
    }
    if (f.transition >= 0) {
      if (nstates == 1) return FieldError("--" + name, "a machine of one state has no transitions");
      return FieldError("--" + name,
                        absl::StrCat("transition ", f.transition, " does not exist (--n",
                                     f.state, " ", ntransitions[f.state], ")"));
    }
    return FieldError("--" + name, "not allowed here");
  }

 private:
  std::map<std::string, std::string> values_;
};

const char* BehaviourName(BehaviourId b) {
  switch (b) {
    case BehaviourId::kExploration: return "exploration";
    case BehaviourId::kStop: return "stop";
    case BehaviourId::kCircling: return "circling";
    case BehaviourId::kColorFollowing: return "color-following";
    case BehaviourId::kColorElusion: return "color-elusion";
  }
  return "?";
}

const char* ConditionName(ConditionId c) {
  switch (c) {
    case ConditionId::kBlackFloor: return "black-floor";
    case ConditionId::kGrayFloor: return "gray-floor";
    case ConditionId::kWhiteFloor: return "white-floor";
    case ConditionId::kFixedProbability: return "fixed-probability";
    case ConditionId::kColorDetection: return "color-detection";
  }
  return "?";
}

const char* ColorName(int code) {
  switch (code) {
    case kCodeYellow: return "yellow";
    case kCodeMagenta: return "magenta";
    case kCodeCyan: return "cyan";
    default: return "off";
  }
}

}  // namespace

absl::StatusOr<Fsm> ParseFsm(std::string_view text) {
  Fields fields;
  if (auto s = fields.Read(text); !s.ok()) return s;
  int nstates = 0;
  if (auto s = fields.TakeInt("nstates", 1, kMaxStates, &nstates); !s.ok()) return s;
  static const std::set<int> kBehaviours = {0, 1, 6, 8, 9};
  static const std::set<int> kConditions = {0, 1, 2, 5, 7};
  static const std::set<int> kCameraColors = {4, 5, 6};
  static const std::set<int> kLeds = {0, 4, 5, 6};
  Fsm fsm;
  fsm.states.resize(nstates);
  std::vector<int> ntransitions(nstates, 0);
  for (int i = 0; i < nstates; ++i) {
    FsmState& st = fsm.states[i];
    const std::string si = std::to_string(i);
    int id = 0;
    if (auto s = fields.TakeInt("s" + si, 0, 0, &id, &kBehaviours); !s.ok()) return s;
    st.behaviour = static_cast<BehaviourId>(id);
    const std::string why = absl::StrCat("state ", i, " runs ", BehaviourName(st.behaviour));
    if (st.behaviour == BehaviourId::kExploration) {
      if (auto s = fields.TakeInt("rwm" + si, 1, 100, &st.rwm); !s.ok()) return s;
    } else if (auto s = fields.Forbid("rwm" + si, why); !s.ok()) {
      return s;
    }
    if (st.behaviour == BehaviourId::kCircling) {
      if (auto s = fields.TakeReal("ang" + si, -90.0, 90.0, &st.angle); !s.ok()) return s;
    } else if (auto s = fields.Forbid("ang" + si, why); !s.ok()) {
      return s;
    }
    if (st.behaviour == BehaviourId::kColorFollowing ||
        st.behaviour == BehaviourId::kColorElusion) {
      if (auto s = fields.TakeInt("clr" + si, 0, 0, &st.color, &kCameraColors); !s.ok()) {
        return s;
      }
    } else if (auto s = fields.Forbid("clr" + si, why); !s.ok()) {
      return s;
    }
    if (auto s = fields.TakeInt("cle" + si, 0, 0, &st.led, &kLeds); !s.ok()) return s;
    if (fields.Has("vel" + si)) {
      double ignored = 0.0;
      if (auto s = fields.TakeReal("vel" + si, -1e9, 1e9, &ignored); !s.ok()) return s;
    }
    if (nstates == 1) {
      if (auto s = fields.Forbid("n" + si, "a machine of one state has no transitions");
          !s.ok()) {
        return s;
      }
      continue;
    }
    int m = 0;
    if (auto s = fields.TakeInt("n" + si, 1, kMaxTransitions, &m); !s.ok()) return s;
    ntransitions[i] = m;
    st.transitions.resize(m);
    for (int j = 0; j < m; ++j) {
      FsmTransition& t = st.transitions[j];
      const std::string ij = si + "x" + std::to_string(j);
      int k = 0;
      if (auto s = fields.TakeInt("n" + ij, 0, nstates - 2, &k); !s.ok()) return s;
      t.target = k < i ? k : k + 1;
      int c = 0;
      if (auto s = fields.TakeInt("c" + ij, 0, 0, &c, &kConditions); !s.ok()) return s;
      t.condition = static_cast<ConditionId>(c);
      if (auto s = fields.TakeReal("p" + ij, 0.0, 1.0, &t.probability); !s.ok()) return s;
      if (t.condition == ConditionId::kColorDetection) {
        if (auto s = fields.TakeInt("l" + ij, 0, 0, &t.color, &kCameraColors); !s.ok()) return s;
      } else if (auto s = fields.Forbid("l" + ij, absl::StrCat("condition ", c, " is ",
                                                              ConditionName(t.condition)));
                 !s.ok()) {
        return s;
      }
    }
  }
  if (auto s = fields.CheckNoneLeft(nstates, ntransitions); !s.ok()) return s;
  return fsm;
}

std::string PrintFsm(const Fsm& fsm) {
  const int n = static_cast<int>(fsm.states.size());
  std::string out = absl::StrCat("--nstates ", n);
  for (int i = 0; i < n; ++i) {
    const FsmState& st = fsm.states[i];
    absl::StrAppend(&out, " --s", i, " ", static_cast<int>(st.behaviour));
    switch (st.behaviour) {
      case BehaviourId::kExploration: absl::StrAppend(&out, " --rwm", i, " ", st.rwm); break;
      case BehaviourId::kCircling:
        absl::StrAppend(&out, " --ang", i, " ", ExactDecimal(st.angle));
        break;
      case BehaviourId::kColorFollowing:
      case BehaviourId::kColorElusion: absl::StrAppend(&out, " --clr", i, " ", st.color); break;
      case BehaviourId::kStop: break;
    }
    absl::StrAppend(&out, " --cle", i, " ", st.led);
    if (n == 1) continue;
    absl::StrAppend(&out, " --n", i, " ", st.transitions.size());
    for (size_t j = 0; j < st.transitions.size(); ++j) {
      const FsmTransition& t = st.transitions[j];
      const int k = t.target < i ? t.target : t.target - 1;
      absl::StrAppend(&out, " --n", i, "x", j, " ", k, " --c", i, "x", j, " ",
                      static_cast<int>(t.condition), " --p", i, "x", j, " ",
                      ExactDecimal(t.probability));
      if (t.condition == ConditionId::kColorDetection) {
        absl::StrAppend(&out, " --l", i, "x", j, " ", t.color);
      }
    }
  }
  return out;
}

std::string FsmToDot(const Fsm& fsm, std::string_view graph_name) {
  std::string out = absl::StrCat("digraph \"", std::string(graph_name), "\" {\n  rankdir=LR;\n",
                                 "  node [shape=box, style=\"rounded,filled\", fontname=Helvetica];\n",
                                 "  edge [fontname=Helvetica, fontsize=10];\n");
  auto fill = [](int led) {
    switch (led) {
      case kCodeYellow: return "#fff59d";
      case kCodeMagenta: return "#f48fb1";
      case kCodeCyan: return "#80deea";
      default: return "#eeeeee";
    }
  };
  for (size_t i = 0; i < fsm.states.size(); ++i) {
    const FsmState& st = fsm.states[i];
    std::string params;
    switch (st.behaviour) {
      case BehaviourId::kExploration: params = absl::StrCat("\\ntau = ", st.rwm); break;
      case BehaviourId::kCircling:
        params = absl::StrCat("\\nangle = ", ExactDecimal(st.angle), " deg");
        break;
      case BehaviourId::kColorFollowing:
      case BehaviourId::kColorElusion: params = absl::StrCat("\\n", ColorName(st.color)); break;
      case BehaviourId::kStop: break;
    }
    absl::StrAppend(&out, "  s", i, " [label=\"", i == 0 ? "start: " : "", "S", i, " ",
                    BehaviourName(st.behaviour), params, "\\nLEDs ", ColorName(st.led),
                    "\", fillcolor=\"", fill(st.led), "\"", i == 0 ? ", penwidth=2" : "",
                    "];\n");
  }
  for (size_t i = 0; i < fsm.states.size(); ++i) {
    for (const FsmTransition& t : fsm.states[i].transitions) {
      std::string label = ConditionName(t.condition);
      if (t.condition == ConditionId::kColorDetection) {
        absl::StrAppend(&label, " ", ColorName(t.color));
      }
      absl::StrAppend(&label, "\\np = ", ExactDecimal(t.probability));
      absl::StrAppend(&out, "  s", i, " -> s", t.target, " [label=\"", label, "\"];\n");
    }
  }
  out += "}\n";
  return out;
}

}  // namespace shepherd::control
