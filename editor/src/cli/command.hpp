// The command registry of the `doodle` executable: each subcommand is one file in commands/
// that registers itself with DOODLE_COMMAND; main.cpp dispatches on the first argument.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace doodle::cli {

// Exit codes of docs/contract.md, "Exit status and errors".
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitUsage = 2;

// Parsed command line: positional arguments, --flags with values, and bare --switches.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // "--fps" -> "30"; switches map to ""
  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
};

struct Command {
  std::string name;
  std::string usage;    // "character --json FILE"
  std::string summary;  // one line
  std::vector<std::string> value_options;  // options that take a value, e.g. "--fps", "-o"
  int (*run)(const Args& args) = nullptr;
  std::vector<std::string> switches;       // options without a value beyond the common ones
};

// Switches every command takes: --help/-h, --json, and --allow-plugins (load plugins from
// outside doodle's own folder that nobody approved yet).
inline const std::vector<std::string>& common_switches() {
  static const std::vector<std::string> names{"--help", "-h", "--json", "--allow-plugins"};
  return names;
}

std::map<std::string, Command>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

// Reports an input error per docs/contract.md: one line on stderr, and with --json an error object on
// stdout. Returns kExitBadInput.
int report_error(const Args& args, const std::string& file, const std::string& message);
// Prints "doodle: LINE" on stderr as one line: control characters and bytes that are not UTF-8 (from
// a file name, a vocabulary, a plugin) are escaped (printable_line). Every diagnostic goes through it.
void print_diagnostic(const std::string& line);
// A usage error: message and the command's usage on stderr; returns kExitUsage.
int report_usage(const std::string& command, const std::string& message);

}  // namespace doodle::cli

#define DOODLE_CLI_CONCAT2(a, b) a##b
#define DOODLE_CLI_CONCAT(a, b) DOODLE_CLI_CONCAT2(a, b)
#define DOODLE_COMMAND(...) \
  static ::doodle::cli::CommandRegistrar DOODLE_CLI_CONCAT(doodle_command_, __LINE__){__VA_ARGS__}
