// Output jobs (docs/contract.md, "Complete or absent"): an animation rendered headless into a
// video, a GIF, a folder of PNG frames or one onion-skin still, or exported as glTF or BVH. Each
// job takes the animated scene, reports its progress, can be cancelled from another thread, and
// leaves its output complete or absent. `doodle render` and `doodle export` are thin wrappers of
// these; the editor runs them on a worker thread for File > Export.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/pipeline.hpp>
#include <doodle/placement.hpp>
#include <doodle/render.hpp>

#include <atomic>
#include <functional>
#include <string>

namespace doodle {

// How a job talks to its caller; both parts are optional.
struct JobControl {
  // Called on the job's thread as work gets done: `done` of `total` steps (frames for a render).
  std::function<void(int done, int total)> progress;
  // Set from any thread to stop the job: it removes what it wrote and fails with "cancelled",
  // and an earlier output of that name stays as it was.
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

// What `doodle render` takes (docs/contract.md, "render").
struct RenderSettings {
  double fps = 30;
  int width = 1280, height = 720;
  CameraMode camera = CameraMode::automatic;
  bool show_skeleton = false;
  int onion_ghosts = 0;  // > 0: one .png still with this many ghost poses instead of the animation
};

// What OUT names: a video by its extension, otherwise a folder of PNG frames. Fails for a .png
// (a still needs onion_ghosts) and other extensions, naming what would do.
enum class RenderOutput { mp4, gif, png_folder };
Result<RenderOutput> render_output_kind(const std::string& out_path);

// The request's own mistakes, found before anything is loaded or drawn (the command line's usage
// errors): an OUT that render_output_kind refuses, an .mp4 of odd width or height, an onion still
// whose OUT is not a .png or whose camera follows.
Result<bool> check_render_request(const std::string& out_path, const RenderSettings& settings);

// Renders `scene`'s animation to out_path (.mp4 and .gif through ffmpeg on PATH, else a folder of
// frame_0000.png ...), or with settings.onion_ghosts the onion-skin still to out_path (.png).
// Fails, with nothing written and an earlier output untouched, when: the request is refused by
// check_render_request; ffmpeg is needed and not on PATH; a pose is not finite (located at
// `source`, the sketch); no offscreen OpenGL context can be made; a write fails (a full disk) or
// ffmpeg fails; the job is cancelled.
Result<bool> render_animation(const AnimatedScene& scene, const std::string& source, const std::string& out_path,
                              const RenderSettings& settings, const JobControl& control = {});
// The same for a sketch over a scene (docs/scene.md): every frame seen from the scene's camera
// (build_scene_view); settings.camera does not apply. The onion still has the ghosts in the scene.
Result<bool> render_animation(const AnimatedInScene& scene, const std::string& source, const std::string& out_path,
                              const RenderSettings& settings, const JobControl& control = {});

// Exports `animation` to out_path as glTF 2.0 (.glb, .gltf) or BVH by its extension, sampled at
// fps, written atomically. Fails when the extension is none of those, the animation cannot be
// exported (located at `source`), the write fails, or the job is cancelled before the write.
Result<bool> export_animation_file(const Animation& animation, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control = {});
// The same onto a rigged humanoid read from rig_path (.glb/.gltf; docs/export.md, "Your own
// character (glTF rig)"): the rig's model with one animation "doodle". Fails as above, and when
// out_path is a .bvh, or the rig file cannot be read, mapped or driven (located at rig_path:
// "RIG: nodes[3]: ...").
Result<bool> export_character_file(const Animation& animation, const std::string& source, const std::string& rig_path,
                                   const std::string& out_path, double fps, const JobControl& control = {});
// The same for a sketch over a scene: every joint where placement puts it (bake's [x, y, z]), the
// rig turning about y with the heading and its limbs to either side of the plane. with_scene:
// the proxies as meshes and the scene's camera too (glTF only: a .bvh then fails).
Result<bool> export_animation_file(const AnimatedInScene& scene, const std::string& source, const std::string& out_path,
                                   double fps, const JobControl& control = {}, bool with_scene = false);

}  // namespace doodle
