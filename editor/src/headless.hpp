// Headless rendering of an animation to a video or PNG frames (EGL, no display): the engine of
// `doodle render` (commands/render.cpp), which the editor's File > Export runs too.
#pragma once
#include <doodle/render.hpp>

#include <string>

#include "cli/command.hpp"

namespace doodle::cli {

struct RenderSettings {
  double fps = 30;
  int width = 1280, height = 720;
  CameraMode camera = CameraMode::automatic;
  bool show_skeleton = false;
  bool progress = true;  // a progress bar on stderr when it is a terminal
  bool progress_lines = false;  // instead "progress DONE/TOTAL" lines on stderr, for the editor to read
  int onion_ghosts = 0;  // > 0: one .png still with this many ghost poses instead of the animation
};

// What OUT names: a video by its extension, otherwise a folder of PNG frames.
enum class RenderOutput { mp4, gif, png_folder };
Result<RenderOutput> render_output_kind(const std::string& out_path);

// The directory on PATH holding an executable `name`, or "" when there is none.
std::string find_on_path(const std::string& name);

// Renders the sketch file's animation to out_path (.mp4, .gif or a folder of frame_0000.png ...),
// or with settings.onion_ghosts the onion-skin still to out_path (.png).
// Errors are reported per docs/contract.md, "Exit status and errors" (one line on stderr; `args`
// carries --json); returns the exit status. Defined in commands/render.cpp beside the command.
int render_sketch_file(const Args& args, const std::string& sketch_path, const std::string& out_path,
                       const RenderSettings& settings);

}  // namespace doodle::cli
