// `doodle vocab list` and `doodle vocab show NAME [--json]`: the vocabularies found, and one
// with its motions, plugins, thresholds and whatever failed to load.
#include <doodle/recognizer.hpp>
#include <doodle/thresholds.hpp>
#include <doodle/vocabulary.hpp>

#include <iostream>

#include "cli/command.hpp"

namespace doodle::cli {
namespace {

nlohmann::json vocabulary_json(const Vocabulary& vocabulary) {
  nlohmann::json motions = nlohmann::json::array();
  for (const auto& motion : vocabulary.motions) {
    nlohmann::json item = {{"name", motion->name}, {"plugin", motion->plugin}, {"backward", motion->has_backward}};
    if (!motion->expression.empty()) item["expression"] = motion->expression;
    item["program"] = motion->program;
    item["summary"] = motion->summary;
    motions.push_back(std::move(item));
  }
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& error : vocabulary.errors) errors.push_back({{"file", error.where}, {"message", error.message}});
  return {{"name", vocabulary.name},
          {"path", vocabulary.path},
          {"character", vocabulary.character_preset},
          {"plugins", vocabulary.plugin_names},
          {"plugin_files", vocabulary.plugin_paths},
          {"motions", motions},
          {"thresholds", vocabulary.threshold_values},
          {"errors", errors}};
}

int list(const Args& args) {
  auto names = list_vocabularies();
  if (args.has("--json")) {
    std::cout << nlohmann::json(names).dump(2) << "\n";
    return kExitOk;
  }
  for (const auto& name : names) std::cout << name << "\n";
  return kExitOk;
}

int show(const Args& args) {
  if (args.positional.size() != 2) return report_usage("vocab", "vocab show needs one NAME");
  auto vocabulary = load_vocabulary(args.positional[1]);
  if (!vocabulary) return report_error(args, "", vocabulary.error().text());
  const Vocabulary& v = **vocabulary;
  if (args.has("--json")) {
    std::cout << vocabulary_json(v).dump(2) << "\n";
  } else {
    std::cout << v.name << " (" << v.path << "), character " << v.character_preset << "\n\nmotions:\n";
    for (const auto& motion : v.motions)
      std::cout << "  " << motion->name << (motion->has_backward ? " (+backward)" : "") << "  ["
                << motion->plugin << "]  " << motion->expression << "  " << motion->summary << "\n";
    std::cout << "\nthresholds:\n";
    for (const auto& info : threshold_table())
      std::cout << "  " << info.name << " = " << v.threshold_values.at(info.name) << "  (" << info.doc << ")\n";
    for (const auto& error : v.errors) std::cout << "error: " << error.text() << "\n";
  }
  return kExitOk;
}

int run(const Args& args) {
  if (args.positional.empty()) return report_usage("vocab", "vocab needs 'list' or 'show NAME'");
  if (args.positional[0] == "list") return list(args);
  if (args.positional[0] == "show") return show(args);
  return report_usage("vocab", "unknown vocab action '" + args.positional[0] + "'");
}

DOODLE_COMMAND({"vocab", "vocab list | vocab show NAME [--json]", "the vocabularies found, or one in detail", {}, &run});

}  // namespace
}  // namespace doodle::cli
