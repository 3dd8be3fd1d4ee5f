// `doodle vocab list`, `doodle vocab show NAME [--json]` and `doodle vocab sheet NAME -o DIR`: the
// vocabularies found; one with its motions, plugins, thresholds and whatever failed to load; and
// its gesture sheet as one SVG picture per motion.
#include <doodle/recognizer.hpp>
#include <doodle/render.hpp>
#include <doodle/synthesis.hpp>
#include <doodle/thresholds.hpp>
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/printable_text.hpp>
#include <doodle/vocabulary.hpp>

#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/command.hpp"
#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

// Loader errors, and the keyframe programs that do not parse (checked here because the synthesis
// stage, which reads programs, sits above the vocabulary stage).
std::vector<Diagnostic> vocabulary_errors(const Vocabulary& vocabulary) {
  std::vector<Diagnostic> errors = vocabulary.errors;
  for (Diagnostic problem : validate_programs(vocabulary.programs)) {
    problem.where = vocabulary.path + "/programs: " + problem.where;
    errors.push_back(std::move(problem));
  }
  return errors;
}

nlohmann::json vocabulary_json(const Vocabulary& vocabulary) {
  nlohmann::json motions = nlohmann::json::array();
  for (const auto& motion : vocabulary.motions) {
    nlohmann::json item = {{"name", motion->name}, {"plugin", motion->plugin}, {"backward", motion->has_backward}};
    if (!motion->expression.empty()) item["expression"] = motion->expression;
    if (!motion->source.empty()) item["source"] = motion->source;
    item["program"] = motion->program;
    item["summary"] = motion->summary;
    motions.push_back(std::move(item));
  }
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& error : vocabulary_errors(vocabulary))
    errors.push_back({{"file", error.where}, {"message", error.message}});
  nlohmann::json gestures = nlohmann::json::array();
  for (const auto& example : vocabulary.gesture_examples) gestures.push_back(example.motion);
  return {{"name", vocabulary.name},
          {"path", vocabulary.path},
          {"character", vocabulary.character_preset},
          {"plugins", vocabulary.plugin_names},
          {"plugin_files", vocabulary.plugin_paths},
          {"motions", motions},
          {"left_out", vocabulary.left_out},
          {"thresholds", vocabulary.threshold_values},
          {"gesture_examples", gestures},
          {"errors", errors}};
}

int list(const Args& args) {
  auto names = list_vocabularies();
  if (args.has("--json")) {
    std::cout << dump_json(nlohmann::json(names), 2) << "\n";
    return kExitOk;
  }
  for (const auto& name : names) std::cout << name << "\n";
  return kExitOk;
}

int show(const Args& args) {
  if (args.positional.size() != 2) return report_usage("vocab", "vocab show needs one NAME");
  auto vocabulary = load_vocabulary(args.positional[1], plugin_policy(args));
  if (!vocabulary) return report_error(args, "", vocabulary.error().text());
  const Vocabulary& v = **vocabulary;
  print_plugin_messages(v);
  if (args.has("--json")) {
    std::cout << dump_json(vocabulary_json(v), 2) << "\n";
  } else {
    // Names and messages come from files: printed as one safe line each (no terminal controls).
    std::cout << printable_line(v.name) << " (" << printable_line(v.path) << "), character " << v.character_preset
              << "\n\nmotions:\n";
    for (const auto& motion : v.motions)
      std::cout << "  " << printable_line(motion->name) << (motion->has_backward ? " (+backward)" : "") << "  ["
                << printable_line(motion->plugin) << "]  " << printable_line(motion->expression) << "  "
                << printable_line(motion->summary)
                << (motion->source.empty() ? "" : "  (declared at " + printable_line(motion->source) + ")") << "\n";
    if (!v.left_out.empty()) {
      std::cout << "\nleft out (registered by its plugins, not used):";
      for (const auto& name : v.left_out) std::cout << " " << printable_line(name);
      std::cout << "\n";
    }
    std::cout << "\nthresholds:\n";
    for (const auto& info : threshold_table())
      std::cout << "  " << info.name << " = " << v.threshold_values.at(info.name) << "  (" << info.doc << ")\n";
    for (const auto& error : vocabulary_errors(v)) std::cout << "error: " << printable_line(error.text()) << "\n";
  }
  return kExitOk;
}

// One SVG per gesture example: DIR/<motion>.svg.
int sheet(const Args& args) {
  if (args.positional.size() != 2) return report_usage("vocab", "vocab sheet needs one NAME");
  if (!args.has("-o") || args.get("-o").empty()) return report_usage("vocab", "vocab sheet needs -o DIR");
  int width = 420, height = 260;
  if (args.has("--size") && !parse_size(args.get("--size"), width, height))
    return report_usage("vocab", "--size must be WxH, e.g. 420x260");
  auto vocabulary = load_vocabulary(args.positional[1], plugin_policy(args));
  if (!vocabulary) return report_error(args, "", vocabulary.error().text());
  const Vocabulary& v = **vocabulary;
  print_plugin_messages(v);
  if (v.gesture_examples.empty()) return report_error(args, v.path, "this vocabulary has no gestures.json examples");
  namespace fs = std::filesystem;
  fs::path dir = fs::path(args.get("-o")).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    return report_error(args, dir.string(), "is a file, not a folder for the pictures");
  fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  fs::create_directories(parent, error);
  if (error) return report_error(args, parent.string(), "cannot create the folder: " + error.message());
  // The pictures are written into a staging folder beside DIR and moved in once all are written:
  // a full disk leaves no partial sheet behind, and an earlier one as it was.
  std::string pattern = (parent / ("." + dir.filename().string() + ".partial-XXXXXX")).string();
  std::vector<char> staging_name(pattern.begin(), pattern.end());
  staging_name.push_back('\0');
  if (!::mkdtemp(staging_name.data()))
    return report_error(args, dir.string(), std::string("cannot create a staging folder beside it: ") + std::strerror(errno));
  fs::path staging = staging_name.data();
  ::chmod(staging.c_str(), 0755);  // it may become DIR itself
  auto fail = [&](const std::string& file, const std::string& message) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    return report_error(args, file, message);
  };
  std::vector<std::string> lines, names;
  for (const GestureExample& example : v.gesture_examples) {
    GesturePicture picture = picture_of_gesture(example, v, width, height);
    std::string svg = draw_list_svg(picture.list, picture.camera, width, height, float(height) / 260.0f, picture.labels);
    // The loader refuses names that are not names; checked again here, where one becomes a file.
    if (!is_valid_name(example.motion)) return fail(v.path, "gesture '" + example.motion + "' is not a name");
    std::string name = example.motion + ".svg";
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    if (auto written = write_file_atomically((staging / name).string(), svg); !written)
      return fail("", "cannot write the picture: " + written.error().text());
    bool shown = false;
    for (const Motion& m : picture.recognition.motions) shown |= m.type == example.motion;
    lines.push_back((dir / name).string() +
                    (shown ? "" : "   (warning: the example is not recognized as " + example.motion + ")"));
  }
  if (!fs::exists(dir, error)) {
    fs::rename(staging, dir, error);
    if (error) return fail(dir.string(), "cannot move the pictures into place: " + error.message());
  } else {
    for (const std::string& name : names) {
      fs::rename(staging / name, dir / name, error);
      if (error) return fail((dir / name).string(), "cannot move the picture into place: " + error.message());
    }
    fs::remove_all(staging, error);
  }
  for (const std::string& line : lines) std::cout << line << "\n";
  return kExitOk;
}

int run(const Args& args) {
  if (args.positional.empty()) return report_usage("vocab", "vocab needs 'list', 'show NAME' or 'sheet NAME -o DIR'");
  if (args.positional[0] == "list") return list(args);
  if (args.positional[0] == "show") return show(args);
  if (args.positional[0] == "sheet") return sheet(args);
  return report_usage("vocab", "unknown vocab action '" + args.positional[0] + "'");
}

DOODLE_COMMAND({"vocab", "vocab list | vocab show NAME [--json] | vocab sheet NAME -o DIR [--size WxH]",
                "the vocabularies found, one in detail, or its gesture sheet as SVG pictures", {"-o", "--size"}, &run, {}});

}  // namespace
}  // namespace doodle::cli
