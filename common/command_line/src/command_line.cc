#include "shepherd/command_line/command_line.h"

#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

namespace shepherd::command_line {
namespace {

// "simulate, run, submit, ..." in the order they were added.
std::string CommandList(const CLI::App& app) {
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (!list.empty()) list += ", ";
    list += sub->get_name();
  }
  return list;
}

bool HasCommand(const CLI::App& app, std::string_view word) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(std::string(word))) return true;
  }
  return false;
}

// "shepherd status": the program and the subcommands selected so far.
std::string CommandPath(const CLI::App& app, std::string_view program) {
  std::string path(program);
  const CLI::App* current = &app;
  for (;;) {
    const std::vector<CLI::App*> selected = current->get_subcommands();
    if (selected.empty()) return path;
    current = selected.front();
    path += " " + current->get_name();
  }
}

int Fail(const std::string& line) {
  std::string text = line;
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  return 1;
}

CLI::Validator Integers(std::uint64_t min, std::uint64_t max, std::string description,
                        std::string wanted) {
  return CLI::Validator(
      [min, max, wanted](std::string& input) -> std::string {
        std::uint64_t value = 0;
        const char* end = input.data() + input.size();
        const auto [ptr, ec] = std::from_chars(input.data(), end, value);
        const bool digits =
            !input.empty() && input.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || ec != std::errc() || ptr != end || value < min || value > max) {
          return "must be " + wanted + ", got '" + input + "'";
        }
        return std::string();
      },
      std::move(description));
}

}  // namespace

std::optional<int> Parse(CLI::App& app, int argc, const char* const* argv,
                         std::string_view program) {
  const std::string name(program);
  if (!app.get_subcommands([](const CLI::App*) { return true; }).empty()) {
    if (argc > 1 && argv[1][0] != '-' && !HasCommand(app, argv[1])) {
      return Fail(name + ": unknown command '" + argv[1] + "' (commands: " + CommandList(app) +
                  ")");
    }
    if (argc <= 1) {
      return Fail(name + ": a command is required (commands: " + CommandList(app) + "; see " +
                  name + " --help)");
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::printf("%s\n", e.what());
    return 0;
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // the callback printed its line
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return 0;
    const std::string path = CommandPath(app, program);
    return Fail(path + ": " + e.what() + " (see " + path + " --help)");
  }
  return std::nullopt;
}

CLI::Validator PositiveInteger() {
  return Integers(1, UINT64_MAX, "POSITIVE", "a positive integer");
}

CLI::Validator NonNegativeInteger() {
  return Integers(0, UINT64_MAX, "NONNEGATIVE", "an integer >= 0");
}

CLI::Validator IntegerRange(std::uint64_t min, std::uint64_t max) {
  const std::string range = std::to_string(min) + " to " + std::to_string(max);
  return Integers(min, max, "INT in " + range, "an integer from " + range);
}

}  // namespace shepherd::command_line
