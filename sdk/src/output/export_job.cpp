// The export job: the animation sampled and built as glTF or BVH bytes (the export stage), then
// written by the one atomic writer, so that the file is complete or absent.
#include <doodle/export.hpp>
#include <doodle/files.hpp>
#include <doodle/output.hpp>

namespace doodle {

Result<bool> export_animation_file(const Animation& animation, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control) {
  auto format = export_format_for_path(out_path);
  if (!format)
    return make_error(out_path,
                      std::string("cannot tell the format: OUT must end in one of ") + supported_export_extensions());
  if (auto replaceable = check_replaceable_file(out_path); !replaceable) return replaceable.error();
  if (auto size = check_output_size(animation, fps); !size) return make_error(source, size.error().text());
  auto bytes = export_animation(animation, *format, fps);
  if (!bytes) return make_error(source, bytes.error().text());
  if (control.cancelled()) return make_error(out_path, "cancelled");
  if (auto written = write_file_atomically(out_path, bytes.value()); !written) return written.error();
  if (control.progress) control.progress(1, 1);
  return true;
}

}  // namespace doodle
