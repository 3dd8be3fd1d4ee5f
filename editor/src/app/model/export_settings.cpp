// The Export dialog's settings: formats, defaults, the output path, validation, the file form.
#include "app/model/export_settings.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

constexpr std::array<ExportFormatInfo, 6> kFormats = {{
    {ExportFormat::mp4, "mp4", "Video (.mp4)", ".mp4", ExportKind::video},
    {ExportFormat::gif, "gif", "GIF (.gif)", ".gif", ExportKind::video},
    {ExportFormat::png_frames, "png_frames", "PNG frames (a folder)", "", ExportKind::video},
    {ExportFormat::glb, "glb", "glTF binary (.glb)", ".glb", ExportKind::animation_file},
    {ExportFormat::gltf, "gltf", "glTF (.gltf)", ".gltf", ExportKind::animation_file},
    {ExportFormat::bvh, "bvh", "BVH (.bvh)", ".bvh", ExportKind::animation_file},
}};

bool is_plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

// The name without an extension the exports know ("walk.mp4" -> "walk"; "walk.v2" stays).
std::string without_known_extension(const std::string& name) {
  fs::path path(name);
  std::string extension = path.extension().string();
  for (const auto& info : kFormats)
    if (*info.extension && extension == info.extension) return path.stem().string();
  return name;
}

}  // namespace

std::span<const ExportFormatInfo> export_formats() { return kFormats; }

const ExportFormatInfo& export_format_info(ExportFormat format) {
  for (const auto& info : kFormats)
    if (info.format == format) return info;
  return kFormats[0];
}

std::optional<ExportFormat> export_format_with_id(const std::string& id) {
  for (const auto& info : kFormats)
    if (id == info.id) return info.format;
  return std::nullopt;
}

ExportSettings default_export_settings(const std::string& document_path, ExportFormat format,
                                       const std::string& fallback_folder) {
  ExportSettings settings;
  fs::path document(document_path);
  std::string stem = document_path.empty() ? "untitled" : document.stem().string();
  std::error_code error;
  settings.folder = document_path.empty() ? fallback_folder : fs::absolute(document, error).parent_path().string();
  settings.name = stem;
  settings.format = ExportFormat::mp4;
  set_export_format(settings, format);
  settings.fps = export_format_info(format).kind == ExportKind::video ? 30 : 60;
  return settings;
}

void set_export_format(ExportSettings& settings, ExportFormat format) {
  settings.format = format;
  settings.name = without_known_extension(settings.name) + export_format_info(format).extension;
}

std::string export_output_path(const ExportSettings& settings) {
  std::string name = settings.name;
  const char* extension = export_format_info(settings.format).extension;
  if (*extension && fs::path(name).extension().empty()) name += extension;
  return (fs::path(settings.folder) / name).string();
}

std::string export_settings_problem(const ExportSettings& settings) {
  if (settings.name.empty()) return "Give the file a name.";
  if (!is_plain_name(settings.name)) return "The file name cannot hold a '/': choose the folder below.";
  std::error_code error;
  if (settings.folder.empty() || !fs::path(settings.folder).is_absolute()) return "Choose a folder (a full path).";
  if (!fs::is_directory(settings.folder, error)) return "The folder " + settings.folder + " is not there.";
  if (settings.fps < kExportMinFps || settings.fps > kExportMaxFps)
    return "The frame rate goes from " + std::to_string(kExportMinFps) + " to " + std::to_string(kExportMaxFps) + ".";
  if (export_format_info(settings.format).kind == ExportKind::video) {
    if (settings.width < kExportMinSize || settings.width > kExportMaxWidth || settings.height < kExportMinSize ||
        settings.height > kExportMaxHeight)
      return "The size goes from " + std::to_string(kExportMinSize) + " x " + std::to_string(kExportMinSize) + " to " +
             std::to_string(kExportMaxWidth) + " x " + std::to_string(kExportMaxHeight) + ".";
    if (settings.format == ExportFormat::mp4 && (settings.width % 2 || settings.height % 2))
      return "An .mp4 needs an even width and height.";
  }
  return "";
}

nlohmann::json export_settings_to_json(const ExportSettings& settings) {
  return {{"format", export_format_info(settings.format).id},
          {"name", settings.name},
          {"folder", settings.folder},
          {"fps", settings.fps},
          {"width", settings.width},
          {"height", settings.height}};
}

std::optional<ExportSettings> export_settings_from_json(const nlohmann::json& json) {
  if (!json.is_object()) return std::nullopt;
  auto text = [&](const char* key) {
    auto it = json.find(key);
    return it != json.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  auto number = [&](const char* key, int low, int high, int fallback) {
    auto it = json.find(key);
    if (it == json.end() || !it->is_number_integer()) return fallback;
    long long value = it->get<long long>();
    return value >= low && value <= high ? int(value) : fallback;
  };
  auto format = export_format_with_id(text("format"));
  std::string name = text("name"), folder = text("folder");
  if (!format || !is_plain_name(name) || !fs::path(folder).is_absolute()) return std::nullopt;
  ExportSettings settings;
  settings.format = *format;
  settings.name = name;
  settings.folder = folder;
  settings.fps = number("fps", kExportMinFps, kExportMaxFps, settings.fps);
  settings.width = number("width", kExportMinSize, kExportMaxWidth, settings.width);
  settings.height = number("height", kExportMinSize, kExportMaxHeight, settings.height);
  return settings;
}

}  // namespace doodle::editor
