// The scene file reader: the bundled example reads, every malformed or hostile value is refused
// with its JSON place, and a wall's window is a hole that rays pass through.
#include <doodle/scene.hpp>
#include <gtest/gtest.h>

#include <fstream>

#include "scene_doodles.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

std::string error_of(const std::string& text, const SceneLimits& limits = {}) {
  auto scene = parse_scene(text, limits);
  return scene ? std::string("(parsed)") : scene.error().text();
}

const Vec3 kCamera{0, 3, 12};
const Vec3 kTarget{0, 1, 0};

std::string with(const std::string& proxies) { return test::scene_text(kCamera, kTarget, proxies); }

TEST(SceneFile, TheBundledExampleReads) {
  auto scene = read_scene_file(test::source_path("examples/figure1c.scene.json"));
  ASSERT_TRUE(scene) << scene.error().text();
  EXPECT_FALSE(scene->solids.empty());
  // The camera sees the street: the ray through the image centre reaches a surface.
  EXPECT_TRUE(cast_ray(*scene, scene->camera.position, scene->camera.ray_direction({0, 0})));
}

TEST(SceneFile, AWindowIsAHoleRaysPassThrough) {
  // A wall across the view at z = 0, 4 m wide and 3 m high, with a window 1 m square in its middle.
  auto scene = parse_scene(with(R"({"type": "wall", "name": "front", "from": [-2, 0], "to": [2, 0], "height": 3,
                                   "thickness": 0.2, "openings": [{"along": [1.5, 2.5], "up": [1, 2]}]})"));
  ASSERT_TRUE(scene) << scene.error().text();
  // Rays falling gently towards the wall: 0.6 m over the 12 m to it.
  const Vec3 down{0, -0.05, -1};
  const Vec3 eye{0, 2.0, 12};
  auto through_window = cast_ray(*scene, eye, glm::normalize(down));
  ASSERT_TRUE(through_window);
  EXPECT_EQ(scene->solids[through_window->solid].name, "ground") << "the ray through the window must miss the wall";
  auto beside_window = cast_ray(*scene, eye + Vec3{1.2, 0, 0}, glm::normalize(down));
  ASSERT_TRUE(beside_window);
  EXPECT_EQ(scene->solids[beside_window->solid].name, "front");
  EXPECT_NEAR(beside_window->point.z, 0.1, 1e-9) << "the wall's near face is half its thickness in front";
  auto below_window = cast_ray(*scene, Vec3{0, 1.5, 12}, glm::normalize(down));
  ASSERT_TRUE(below_window);
  EXPECT_EQ(scene->solids[below_window->solid].name, "front") << "the wall under the sill is solid";
}

TEST(SceneFile, ARampRisesTheWayItSays) {
  auto scene = parse_scene(with(R"({"type": "ramp", "min": [0, 0, -1], "max": [4, 1, 1], "rises_towards": "+x"})"));
  ASSERT_TRUE(scene) << scene.error().text();
  for (double x : {0.5, 2.0, 3.5}) {
    auto hit = cast_ray(*scene, Vec3{x, 5, 0}, Vec3{0, -1, 0});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->point.y, x / 4, 1e-9) << "at x = " << x;
    EXPECT_GT(hit->normal.y, 0.9);
  }
}

TEST(SceneFile, ErrorsNameTheirPlace) {
  const std::pair<std::string, std::string> cases[] = {
      {"[]", "a scene file is a JSON object"},
      {R"({"format": "motion-doodle", "version": 1})", "format: must be \"doodle-scene\""},
      {R"({"format": "doodle-scene", "version": 2})", "version: unsupported version 2"},
      {R"({"format": "doodle-scene", "version": 1, "proxies": []})", "camera: missing"},
      {R"({"format": "doodle-scene", "version": 1, "camera": {"position": [0, 1, 5], "target": [0, 1, 0], "fov": 50},
          "camera": {}})", "twice"},
      {test::scene_text(kCamera, kTarget, "", 200), "camera.fov: 200 is outside [5, 150] degrees"},
      {test::scene_text(kTarget, kTarget, ""), "camera.target: is where the camera is"},
      {test::scene_text({0, 9, 0}, {0, 0, 0}, ""), "camera.target: is straight above or below the camera"},
      {with(R"({"type": "box", "min": [0, 0, 0], "max": [1e999, 1, 1]})"), "number overflow"},
      {with(R"({"type": "box", "min": [0, 0, 0], "max": [1, -1, 1]})"), "proxies[1].max: must be above min in y"},
      {with(R"({"type": "box", "min": [0, 0, 0], "max": [1, 1]})"), "proxies[1].max: must be an array of 3 numbers"},
      {with(R"({"type": "box", "min": [0, 0, 0], "max": [1, 1, "1"]})"), "proxies[1].max[2]: not a number"},
      {with(R"({"type": "box", "min": [-1e9, 0, 0], "max": [1, 1, 1]})"), "proxies[1].min[0]"},
      {with(R"({"type": "tree"})"), "proxies[1].type: \"tree\" is not a proxy type"},
      {with(R"({"type": "box", "name": "../x", "min": [0, 0, 0], "max": [1, 1, 1]})"), "proxies[1].name"},
      {with(R"({"type": "ramp", "min": [0, 0, 0], "max": [1, 1, 1], "rises_towards": "up"})"), "proxies[1].rises_towards"},
      {with(R"({"type": "wall", "from": [0, 0], "to": [2, 0], "height": 2, "thickness": 0.2,
                "openings": [{"along": [0.5, 3], "up": [0.5, 1]}]})"), "proxies[1].openings[0].along[1]"},
      {with(R"({"type": "wall", "from": [0, 0], "to": [2, 0], "height": 2, "thickness": 0.2,
                "openings": [{"along": [0.2, 1], "up": [0.5, 1]}, {"along": [0.8, 1.5], "up": [0.7, 1.5]}]})"),
       "proxies[1].openings[1]: overlaps openings[0]"},
      {with(R"({"type": "wall", "from": [0, 0], "to": [0, 0], "height": 2, "thickness": 0.2})"), "proxies[1].to"},
      {with(R"({"type": "box", "min": [-1, 2, 11], "max": [1, 4, 13]})"), "camera.position: is inside box (proxies[1])"},
  };
  for (const auto& [text, expected] : cases) {
    std::string error = error_of(text);
    EXPECT_NE(error.find(expected), std::string::npos) << "input: " << text << "\nerror: " << error;
  }
}

TEST(SceneFile, SizesAreBounded) {
  SceneLimits limits;
  limits.max_proxies = 3;
  std::string box = R"({"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]})";
  EXPECT_NE(error_of(with(box + "," + box + "," + box), limits).find("proxies: more than 3 proxies"), std::string::npos);
  limits = {};
  limits.max_solids = 4;
  // A wall with two windows is cut into more than four pieces.
  std::string wall = R"({"type": "wall", "from": [0, 0], "to": [4, 0], "height": 2, "thickness": 0.2,
                         "openings": [{"along": [0.5, 1], "up": [0.5, 1]}, {"along": [2, 3], "up": [0.5, 1.5]}]})";
  EXPECT_NE(error_of(with(wall), limits).find("pieces"), std::string::npos) << error_of(with(wall), limits);
  limits = {};
  limits.max_bytes = 10;
  EXPECT_NE(error_of(with(""), limits).find("file too large"), std::string::npos);
}

TEST(SceneFile, FileErrorsNameTheFile) {
  auto folder = test::scratch_folder("scene-file");
  auto missing = read_scene_file((folder / "none.json").string());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().text().find("none.json: cannot open file"), std::string::npos);
  auto directory = read_scene_file(folder.string());
  ASSERT_FALSE(directory);
  EXPECT_NE(directory.error().text().find("is a folder, not a scene file"), std::string::npos);
  std::ofstream(folder / "bad.json") << with(R"({"type": "box"})");
  auto bad = read_scene_file((folder / "bad.json").string());
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().text().find("bad.json: proxies[1].min: missing"), std::string::npos) << bad.error().text();
}

}  // namespace
}  // namespace doodle
