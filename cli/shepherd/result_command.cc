// shepherd result JOB: the best design, its cost and a CSV of every evaluation.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "fsm_dot.h"
#include "service_cli.h"

namespace shepherd::cli {

void AddResultCommand(CLI::App& app) {
  auto dot_path = std::make_shared<std::string>();
  auto svg_path = std::make_shared<std::string>();
  auto evaluations_path = std::make_shared<std::string>();
  CLI::App* cmd = AddClientCommand(
      app, "result", "Print a job's best design, its cost and the CSV of every evaluation",
      JobArgument::kRequired, "job id", [dot_path, svg_path, evaluations_path](const ClientCall& call) {
        const proto::JobResult result = ValueOrExit(call.client.Result(call.job));
        if (!dot_path->empty()) {
          if (!result.has_best()) ExitWithError("--dot: job has no design yet");
          WriteFsmDotOrExit(result.best().controller(), *dot_path);
          if (*dot_path == "-") return;  // stdout holds the graph alone
        }
        if (!svg_path->empty()) {
          if (!result.has_best()) ExitWithError("--svg: job has no design yet");
          WriteFsmSvgOrExit(result.best().controller(), *svg_path);
          if (*svg_path == "-") return;  // stdout holds the drawing alone
        }
        if (!evaluations_path->empty()) {
          const std::string csv =
              client::EvaluationsCsv(call.job, ValueOrExit(call.client.Evaluations(call.job)));
          if (*evaluations_path == "-") {
            std::cout << csv;
            return;  // stdout holds the CSV alone
          }
          std::ofstream out(*evaluations_path, std::ios::trunc);
          out << csv;
          out.close();
          if (!out) ExitWithError("--evaluations: cannot write '" + *evaluations_path + "'");
        }
        PrintResult(result, call.options.json);
      });
  cmd->add_option("--evaluations", *evaluations_path,
                  "also fetch every finished evaluation over the connection and write it as "
                  "CSV to FILE ('-': stdout), from any machine (the path the master prints is "
                  "on the master's machine)");
  cmd->add_option("--dot", *dot_path,
                  "also write the best design (Pistacchio) as a Graphviz graph to FILE ('-': "
                  "stdout)");
  cmd->add_option("--svg", *svg_path,
                  "also draw the best design (Pistacchio) as a state machine in SVG to FILE ('-': "
                  "stdout; Graphviz's library, no `dot` needed)");
}

}  // namespace shepherd::cli
