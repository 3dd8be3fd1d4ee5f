// Command registry and the error reporting shared by every subcommand.
#include "cli/command.hpp"

#include <doodle/printable_text.hpp>
#include <doodle/json_text.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

namespace doodle::cli {

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

std::map<std::string, Command>& command_registry() {
  static std::map<std::string, Command> registry;
  return registry;
}

CommandRegistrar::CommandRegistrar(Command command) {
  std::string name = command.name;
  command_registry()[name] = std::move(command);
}

int report_error(const Args& args, const std::string& file, const std::string& message) {
  std::string line = file.empty() ? message : file + ": " + message;
  print_diagnostic("error: " + line);
  if (args.has("--json")) {
    nlohmann::json error = {{"error", {{"message", line}}}};
    std::cout << dump_json(error, 2) << "\n";
  }
  return kExitBadInput;
}

void print_diagnostic(const std::string& line) { std::cerr << "doodle: " << printable_line(line) << "\n"; }

int report_usage(const std::string& command, const std::string& message) {
  print_diagnostic(message);
  auto& registry = command_registry();
  auto it = registry.find(command);
  if (it != registry.end())
    std::cerr << "usage: doodle " << it->second.usage << "\n";
  else
    std::cerr << "run 'doodle --help' for the commands\n";
  return kExitUsage;
}

}  // namespace doodle::cli
