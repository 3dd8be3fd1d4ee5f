// Entry point of `doodle`: dispatches to the subcommand named by the first argument; with no
// argument it opens the editor (or, with no display, says how to render headless).
#include <doodle/plugin_calls.hpp>

#include <iostream>
#include <string>

#include "cli/command.hpp"

namespace {

using namespace doodle::cli;

void print_help() {
  std::cout << "doodle " DOODLE_VERSION " - sketch a character, doodle its motion, watch it move\n\n"
            << "usage: doodle <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : command_registry()) {
    std::string usage = "  " + command.usage;
    if (usage.size() < 44)
      usage.resize(44, ' ');
    else
      usage += "\n" + std::string(44, ' ');
    std::cout << usage << command.summary << "\n";
  }
  std::cout << "\n  --help, -h                                this text\n"
            << "  --version                                 the version\n"
            << "  --allow-plugins                           load plugins from outside doodle's own folder that\n"
            << "                                            nobody approved yet (a plugin is a program)\n"
            << "\nExit status: 0 success, 1 bad input or failed inference, 2 usage error.\n";
}

// Splits argv into positionals and options; options listed in value_options take the next
// argument (or "--opt=value"). Returns false with a message on a malformed line.
bool parse_args(const Command& command, int argc, char** argv, Args& args, std::string& problem) {
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' && arg != "-") {
      std::string value;
      bool has_value = false;
      if (auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_value = true;
      }
      bool takes_value = false, is_switch = false;
      for (const auto& name : command.value_options) takes_value |= (name == arg);
      for (const auto& name : command.switches) is_switch |= (name == arg);
      for (const auto& name : common_switches()) is_switch |= (name == arg);
      if (!takes_value && !is_switch) {
        problem = "unknown option " + arg;
        return false;
      }
      if (is_switch && has_value) {
        problem = "option " + arg + " takes no value";
        return false;
      }
      if (takes_value && !has_value) {
        if (i + 1 >= argc) {
          problem = "option " + arg + " needs a value";
          return false;
        }
        value = argv[++i];
      }
      args.options[arg] = value;
    } else {
      args.positional.push_back(arg);
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // A plugin that crashes after its trial run is named, with the call that was running.
  doodle::install_crash_report();
  std::string name = argc > 1 ? argv[1] : "edit";
  if (name == "--help" || name == "-h" || name == "help") {
    print_help();
    return kExitOk;
  }
  if (name == "--version") {
    std::cout << "doodle " DOODLE_VERSION "\n";
    return kExitOk;
  }
  auto& registry = command_registry();
  auto it = registry.find(name);
  if (it == registry.end()) {
    if (name == "edit") {
      std::cerr << "doodle: the editor is not built yet; try 'doodle --help'\n";
      return kExitUsage;
    }
    return report_usage("", "unknown command '" + name + "'");
  }
  Args args;
  std::string problem;
  if (!parse_args(it->second, argc, argv, args, problem)) return report_usage(name, problem);
  if (args.has("--help") || args.has("-h")) {
    std::cout << "usage: doodle " << it->second.usage << "\n" << it->second.summary << "\n";
    return kExitOk;
  }
  try {
    return it->second.run(args);
  } catch (const std::exception& error) {
    return report_error(args, "", std::string("internal error: ") + error.what());
  }
}
