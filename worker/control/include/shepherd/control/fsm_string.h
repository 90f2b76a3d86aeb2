// The FSM string (SPEC 4, AutoMoDe-compatible) and a Graphviz rendering of a machine.
//
// Example: "--nstates 2 --s0 0 --rwm0 50 --cle0 5 --n0 1 --n0x0 0 --c0x0 7 --p0x0 0.5
// --l0x0 4 --s1 8 --clr1 4 --cle1 6 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.1".
// Switches may come in any order; each appears once. `--vel<i> X` (AutoMoDe's) is accepted
// and ignored. A transition's `--n<i>x<j> k` indexes the states other than i.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "shepherd/control/fsm.h"

namespace shepherd::control {

// Parses an FSM string. Rejects anything missing, unknown, duplicated, out of range,
// malformed or inconsistent (e.g. `--rwm1` on a state that does not explore, `--n0` with one
// state, `--s2` with two states) with InvalidArgument "FSM string: <field>: <what>".
absl::StatusOr<Fsm> ParseFsm(std::string_view text);

// The canonical FSM string of a valid machine: switches in the order nstates, then per state
// s, rwm/ang/clr, cle, n, and per transition nixj, cixj, pixj, lixj (the order of
// configs/pistacchio/parameters.txt, so that it equals the irace command line); reals in the
// shortest decimal text that reads back exactly. ParseFsm(PrintFsm(x)) == x.
std::string PrintFsm(const Fsm& fsm);

// Numbers in PrintFsm and FsmToDot: shepherd::ExactDecimal (common/exact_double.h).

// A readable Graphviz (dot) rendering: one node per state labelled with its behaviour and
// parameters (filled with its LED colour), one edge per transition labelled with its
// condition and probability.
std::string FsmToDot(const Fsm& fsm, std::string_view graph_name = "fsm");

}  // namespace shepherd::control
