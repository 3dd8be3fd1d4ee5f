// The Export dialog's choices for one document (format, file name, folder, frame rate, size), the
// file they name and what is wrong with them, without ImGui. The editor remembers them per
// document in its settings (editor_settings.hpp).
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <span>
#include <string>

#include "app/model/export_job.hpp"

namespace doodle::editor {

enum class ExportFormat { mp4, gif, png_frames, glb, gltf, bvh };

struct ExportFormatInfo {
  ExportFormat format;
  const char* id;         // "mp4", "png_frames": how the settings file names it
  const char* label;      // "Video (.mp4)", as the dialog and the menu show it
  const char* extension;  // ".mp4"; "" for a folder of PNG frames
  ExportKind kind;        // a render (video, frames) or an animation file (glTF, BVH)
};
std::span<const ExportFormatInfo> export_formats();
const ExportFormatInfo& export_format_info(ExportFormat format);
std::optional<ExportFormat> export_format_with_id(const std::string& id);

struct ExportSettings {
  ExportFormat format = ExportFormat::mp4;
  std::string name;                // the file's name (a folder's for PNG frames), no folder in it
  std::string folder;              // absolute
  int fps = 30;                    // frames a second, of the video or of the animation file's samples
  int width = 1280, height = 720;  // pixels of a video or PNG frames; unused by glTF and BVH
  bool operator==(const ExportSettings&) const = default;
};

// Limits of the dialog's numbers, also applied to what the settings file says.
constexpr int kExportMinFps = 1, kExportMaxFps = 240;
constexpr int kExportMinSize = 16, kExportMaxWidth = 7680, kExportMaxHeight = 4320;

// A document's first settings for `format`: the document's own name and folder (for an untitled
// one "untitled" in `fallback_folder`), `doodle render`'s frame rate and size for a render and
// `doodle export`'s 60 frames a second for an animation file.
ExportSettings default_export_settings(const std::string& document_path, ExportFormat format,
                                       const std::string& fallback_folder);

// Another format: the name's extension follows it ("walk.mp4" -> "walk.gif", "walk" for frames).
void set_export_format(ExportSettings& settings, ExportFormat format);

// folder/name, with the format's extension added when the name has none.
std::string export_output_path(const ExportSettings& settings);

// Why these settings cannot be exported, for the dialog to say ("" when they can): an empty name
// or one with a '/' in it, a folder that is not there, a frame rate or size out of range, an
// odd width or height for an .mp4.
std::string export_settings_problem(const ExportSettings& settings);

// The settings file's form; reading takes only what is valid (a name with a '/', a relative
// folder, numbers out of range are dropped for the defaults) and never fails.
nlohmann::json export_settings_to_json(const ExportSettings& settings);
std::optional<ExportSettings> export_settings_from_json(const nlohmann::json& json);

}  // namespace doodle::editor
