// `doodle export FILE -o OUT [--fps N] [--character RIG] [--with-scene]`: writes the animation as
// glTF 2.0 (.glb, or .gltf with the buffer embedded) or BVH, sampled at N frames per second
// (default 60, the same as `bake`, so that an export and a bake with the same --fps have their
// frames at the same times); a sketch over a scene in 3D, as `bake` places it, with --with-scene
// its proxies and camera too; with --character, on the rigged humanoid of RIG (.glb/.gltf, 2D
// only). The work is the SDK's export job (doodle/output.hpp).
#include <doodle/export.hpp>
#include <doodle/output.hpp>

#include <string>

#include "cli/scene_loading.hpp"

namespace doodle::cli {
namespace {

constexpr double kDefaultFps = 60;

int run(const Args& args) {
  int code = kExitOk;  // options were checked against the command's list (and the common switches)
  auto path = single_file_argument("export", args, code);
  if (!path) return code;
  const std::string out = args.get("-o");
  if (out.empty()) return report_usage("export", std::string("missing -o OUT (") + supported_export_extensions() + ")");
  if (!export_format_for_path(out))
    return report_usage(
        "export", "cannot tell the format of '" + out + "': OUT must end in one of " + supported_export_extensions());
  auto fps = positive_option("export", args, "--fps", kDefaultFps, code);
  if (!fps) return code;
  const bool on_character = args.has("--character");
  const std::string character = args.get("--character");
  if (on_character && character.empty()) return report_usage("export", "--character needs a .glb or .gltf file");
  if (on_character && *export_format_for_path(out) == ExportFormat::bvh)
    return report_usage("export", "--character writes .glb or .gltf, not .bvh: OUT must end in .glb or .gltf");
  if (args.has("--with-scene") && *export_format_for_path(out) == ExportFormat::bvh)
    return report_usage("export", "--with-scene writes .glb or .gltf, not .bvh: a BVH holds no meshes");

  auto sketch = read_sketch_or_report(args, *path, code);
  if (!sketch) return code;
  if (on_character && !sketch->scene.empty())
    return report_error(args, *path, "--character drives a rig with a 2D sketch only; this one has a scene");
  if (!sketch->scene.empty()) {  // 3D: every joint where bake places it in the scene
    auto in_scene = animate_in_scene_or_report(args, *path, *sketch, code);
    if (!in_scene) return code;
    if (auto written = export_animation_file(*in_scene, *path, out, *fps, {}, args.has("--with-scene")); !written)
      return report_error(args, "", written.error().text());
    return kExitOk;
  }
  if (args.has("--with-scene"))
    return report_error(args, *path, "--with-scene: this sketch names no scene (a \"scene\" field), it is 2D");
  auto scene = animate_scene_or_report(args, *path, *sketch, code);
  if (!scene) return code;
  auto written = on_character ? export_character_file(scene->animation, *path, character, out, *fps)
                              : export_animation_file(scene->animation, *path, out, *fps);
  if (!written) return report_error(args, "", written.error().text());
  return kExitOk;
}

DOODLE_COMMAND(Command{"export",
                       "export FILE -o OUT [--fps N] [--character RIG] [--with-scene]",
                       "writes the animation as .glb/.gltf (skinned skeleton + animation) or .bvh",
                       {"-o", "--fps", "--character"},
                       &run,
                       {"--with-scene"}});

}  // namespace
}  // namespace doodle::cli
