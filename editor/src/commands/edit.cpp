// `doodle` / `doodle edit [FILE]`: opens the editor (editor/src/app), or says why it cannot.
#include <iostream>

#include "cli/command.hpp"
#ifdef DOODLE_HAVE_EDITOR_UI
#include "app/ui/editor_app.hpp"
#endif

namespace doodle::cli {
namespace {

int run(const Args& args) {
  if (args.positional.size() > 1) return report_usage("edit", "at most one FILE");
#ifdef DOODLE_HAVE_EDITOR_UI
  editor::EditorOptions options;
  if (!args.positional.empty()) options.file = args.positional[0];
  options.record_input = args.get("--record");
  options.replay_input = args.get("--replay");
  return editor::run_editor(options);
#else
  std::cerr << "doodle: error: this doodle was built without the editor (GLFW 3.3 and Dear ImGui were not found,\n"
               "or DOODLE_EDITOR was off). Install libglfw3-dev and libimgui-dev and rebuild, or use the\n"
               "headless commands: doodle render FILE -o OUT, doodle recognize FILE (see doodle --help).\n";
  return kExitBadInput;
#endif
}

DOODLE_COMMAND({"edit",
                "edit [FILE] [--record LOG] [--replay LOG]",
                "open the editor (the default with no command); --record writes the session's input log at exit,"
                " --replay plays one into the document at start",
                {"--record", "--replay"},
                &run,
                {}});

}  // namespace
}  // namespace doodle::cli
