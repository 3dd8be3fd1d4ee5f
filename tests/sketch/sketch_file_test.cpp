// Sketch file reader and writer: round trips, located errors, and survival on hostile input.
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/printable_text.hpp>
#include <doodle/sketch.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

#include "sketch/plain_sketch.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

const char* kValid = R"({"format": "motion-doodle", "version": 1, "vocabulary": "human",
  "character": {"preset": "human"},
  "motion": [[[0, 0, 0], [0.1, 0.1, 0.05], [0.2, 0, 0.1]], [[0.3, 0, 0.5], [0.4, 0.2, 0.6]]]})";

std::string error_of(std::string_view text) {
  auto result = parse_sketch(text);
  return result ? std::string("(no error)") : result.error().text();
}

TEST(SketchFile, ReadsTheContractExample) {
  auto sketch = parse_sketch(kValid);
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->vocabulary, "human");
  EXPECT_EQ(sketch->character.preset, "human");
  ASSERT_EQ(sketch->motion.size(), 2u);
  EXPECT_EQ(sketch->motion[0].size(), 3u);
  EXPECT_DOUBLE_EQ(sketch->motion[1][1].y, 0.2);
  MotionPoints flat = flatten_motion(sketch->motion);
  EXPECT_EQ(flat.points.size(), 5u);
  EXPECT_EQ(flat.stroke_starts, (std::vector<size_t>{0, 3}));
  EXPECT_TRUE(flat.is_stroke_start(3));
  EXPECT_FALSE(flat.is_stroke_start(2));
}

TEST(SketchFile, VocabularyDefaultsToHuman) {
  auto sketch = parse_sketch(R"({"format":"motion-doodle","version":1,"character":{"preset":"mechbot"}})");
  ASSERT_TRUE(sketch);
  EXPECT_EQ(sketch->vocabulary, "human");
  EXPECT_TRUE(sketch->motion.empty());
}

TEST(SketchFile, WriterOutputReadsBackEqual) {
  SketchFile sketch;
  sketch.vocabulary = "mechbot";
  sketch.character.strokes = {{{0, 0, 0}, {0.5, 1.25, 0}}, {{1e-9, -3.5, 0}}};
  sketch.motion = {{{0, 0, 0}, {0.1234567890123, 0.3, 0.01}}, {{0.5, 0, 0.02}}};
  sketch.extra_top["author"] = "ada";
  auto back = parse_sketch(write_sketch(sketch));
  ASSERT_TRUE(back) << back.error().text();
  EXPECT_EQ(*back, sketch);
  sketch.character.strokes_have_time = true;
  sketch.character.strokes[0][1].t = 2.5;
  back = parse_sketch(write_sketch(sketch));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, sketch);
}

TEST(SketchFile, UnknownKeysArePreservedNotErrors) {
  auto sketch = parse_sketch(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
                                 "motion":[],"editor":{"zoom":2}})");
  ASSERT_TRUE(sketch);
  auto again = parse_sketch(write_sketch(*sketch));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->extra_top["editor"]["zoom"], 2);
}

// Unknown keys are kept up to 100,000 values in all; a larger one is read past and not written
// back (a copy of ten million numbers under a memory limit once aborted as it was freed).
TEST(SketchFile, AHugeUnknownKeyIsReadPastAndASmallOneKept) {
  std::string huge = "[0";
  for (int i = 0; i < 200'000; ++i) huge += ",0";
  huge += "]";
  auto sketch = parse_sketch(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[],)"
                             R"("editor":{"zoom":2},"samples":)" + huge + "}");
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->extra_top["editor"]["zoom"], 2);
  EXPECT_FALSE(sketch->extra_top.contains("samples"));
}

TEST(SketchFile, ErrorsNameTheirPlace) {
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"strokes":[[[0,0]],[[0,0]],[[0,0]],
                        [[0,0],[1,1],[2,2],[3,3],[4,4],[5,5],[6,6],[7,7],[8,8],[9,9],[10,10],[11,11],[1,"x"]]]}})"),
            "character.strokes[3][12]: not a number: y");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
                        "motion":[[[0,0,0],[0,0,1],[0,0,0.5]]]})"),
            "motion[0][2]: t goes backwards (0.5 after 1)");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
                        "motion":[[[0,0,1]],[[0,0,0.5]]]})"),
            "motion[1][0]: t goes backwards (0.5 after 1)");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[0,0]]]})"),
            "motion[0][0]: a motion point needs [x, y, t]");
  EXPECT_EQ(error_of(R"({"format":"other","version":1})"), "format: must be \"motion-doodle\"");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":2,"character":{"preset":"human"}})"),
            "version: unsupported version 2 (this reader reads 1)");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1})"), "character: missing");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human","strokes":[]}})"),
            "character: needs exactly one of \"preset\" and \"strokes\"");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":{}})"),
            "motion: must be an array of strokes");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[0,0,0,0]]]})"),
            "motion[0][0]: a point has 2 or 3 numbers, this one has 4");
}

TEST(SketchFile, AVocabularyOrPresetIsANameNeverAPath) {
  for (const char* bad : {"/tmp/evil", "../human", "./human", "human/..", "a b", ""}) {
    std::string text = std::string(R"({"format":"motion-doodle","version":1,"vocabulary":")") + bad +
                       R"(","character":{"preset":"human"}})";
    std::string error = error_of(text);
    EXPECT_EQ(error.rfind("vocabulary: ", 0), 0u) << bad << ": " << error;
    EXPECT_NE(error.find("never gives a path"), std::string::npos) << error;
  }
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"../../etc"}})").rfind(
                "character.preset: ", 0),
            0u);
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"vocabulary":"my-vocab_2","character":{"preset":"human"}})"),
            "(no error)");
}

// "scene" (docs/scene.md): a relative path that stays in the sketch's folder; anything else is
// refused with the key's place before any file is looked at.
std::string with_scene(const std::string& scene_json) {
  std::string text = kValid;
  return text.substr(0, text.size() - 1) + ", \"scene\": " + scene_json + "}";
}

TEST(SketchFile, ASceneIsARelativePathThatRoundTrips) {
  auto sketch = parse_sketch(with_scene("\"scenes/street.scene.json\""));
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->scene, "scenes/street.scene.json");
  EXPECT_FALSE(sketch->extra_top.contains("scene"));
  auto again = parse_sketch(write_sketch(*sketch));
  ASSERT_TRUE(again) << again.error().text();
  EXPECT_EQ(*again, *sketch);
  auto without = parse_sketch(kValid);
  ASSERT_TRUE(without);
  EXPECT_EQ(write_sketch(*without).find("scene"), std::string::npos) << "a 2D sketch gains no scene key";
}

TEST(SketchFile, HostileScenesAreRefusedWithTheirPlace) {
  const std::pair<std::string, std::string> cases[] = {
      {"\"/etc/passwd\"", "scene: \"/etc/passwd\" is an absolute path"},
      {"\"~/scene.json\"", "is an absolute path"},
      {"\"../outside.json\"", "climbs out with \"..\""},
      {"\"a/../../outside.json\"", "climbs out with \"..\""},
      {"\"a\\\\b.json\"", "a backslash"},
      {"\"a\\nb.json\"", "control character"},
      {"\"\"", "scene: is empty"},
      {"5", "scene: must be a relative path"},
      {"{\"path\": \"x\"}", "scene: must be a relative path"},
      {"\"" + std::string(300, 'a') + "\"", "scene: is longer than 255 characters"},
  };
  for (const auto& [value, expected] : cases) {
    std::string error = error_of(with_scene(value));
    EXPECT_NE(error.find(expected), std::string::npos) << "scene: " << value << "\nerror: " << error;
  }
}

TEST(SketchFile, ASceneResolvesOnlyInsideTheSketchsFolder) {
  namespace fs = std::filesystem;
  fs::path root = test::scratch_folder("scene-path");
  fs::create_directories(root / "sketches" / "scenes");
  fs::create_directories(root / "elsewhere");
  std::ofstream(root / "sketches" / "scenes" / "street.json") << "{}";
  std::ofstream(root / "elsewhere" / "secret.json") << "{}";
  fs::create_symlink(root / "elsewhere", root / "sketches" / "escape");
  fs::create_symlink(root / "elsewhere" / "secret.json", root / "sketches" / "link.json");
  fs::create_symlink(root / "sketches" / "scenes" / "street.json", root / "sketches" / "inside.json");
  const std::string sketch = (root / "sketches" / "doodle.json").string();

  auto good = resolve_scene_path(sketch, "scenes/street.json");
  ASSERT_TRUE(good) << good.error().text();
  EXPECT_TRUE(fs::equivalent(good.value(), root / "sketches" / "scenes" / "street.json"));
  auto linked_inside = resolve_scene_path(sketch, "inside.json");
  EXPECT_TRUE(linked_inside) << "a link that stays inside is fine";
  for (const char* escape : {"escape/secret.json", "link.json"}) {
    auto refused = resolve_scene_path(sketch, escape);
    ASSERT_FALSE(refused) << escape;
    EXPECT_NE(refused.error().text().find("leads outside the sketch's folder"), std::string::npos) << refused.error().text();
  }
  auto missing = resolve_scene_path(sketch, "scenes/none.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().text().find("scene: \"scenes/none.json\": no such file"), std::string::npos);
  auto folder = resolve_scene_path(sketch, "scenes");
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().text().find("not a regular file"), std::string::npos);
}

TEST(SketchFile, AKeyGivenTwiceIsRefusedWithItsPlace) {
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"vocabulary":"human","vocabulary":"mechbot",
                        "character":{"preset":"human"}})"),
            "vocabulary: key given twice in one object");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},
                        "motion":[[[0,0,0]]],"extra":[{"a":1},{"b":2,"b":3}]})"),
            "extra[1].b: key given twice in one object");
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human","preset":"mechbot"}})"),
            "character.preset: key given twice in one object");
  // Far into a long array of objects (a unknown key may hold anything), still found where it is.
  std::string many = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[0,0,0]]],"extra":[)";
  for (int i = 0; i < 200000; ++i) many += R"({"a":1},)";
  many += R"({"a":1,"a":2}]})";
  EXPECT_EQ(error_of(many), "extra[200000].a: key given twice in one object");
}

TEST(AtomicWriter, ADirectoryInTheWayOrAMissingFolderFailsAndKeepsTheOldFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("doodle-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir / "in_the_way");
  std::string path = (dir / "kept.json").string();
  ASSERT_TRUE(write_file_atomically(path, "old"));
  auto onto_directory = write_file_atomically((dir / "in_the_way").string(), "new");
  ASSERT_FALSE(onto_directory);
  EXPECT_NE(onto_directory.error().text().find("is a directory"), std::string::npos) << onto_directory.error().text();
  size_t entries = 0;
  for (auto& entry : fs::directory_iterator(dir)) (void)entry, ++entries;
  EXPECT_EQ(entries, 2u) << "no temporary is left behind";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "old");
  fs::remove_all(dir);
  auto missing_folder = write_file_atomically((dir / "gone/x.json").string(), "new");
  EXPECT_FALSE(missing_folder);
}

TEST(AtomicWriter, AReplacedFileKeepsItsPermissions) {
  namespace fs = std::filesystem;
  fs::path dir = test::scratch_folder("atomic-mode");
  std::string path = (dir / "private.glb").string();
  ASSERT_TRUE(write_file_atomically(path, "old"));
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0644u) << "a new file";
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  ASSERT_TRUE(write_file_atomically(path, "new"));
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u) << "replacing a private file must not make it readable by others";
  fs::remove_all(dir);
}

// nlohmann stops at a NUL byte as at the end of the input: what follows it would be ignored.
TEST(SketchFile, ANulByteIsRefusedWithItsLineAndColumn) {
  std::string text = "{\"format\":\"motion-doodle\",\"version\":1,\"character\":{\"preset\":\"human\"}}";
  EXPECT_EQ(error_of(text), "(no error)");
  size_t column = text.size() + 1;
  EXPECT_EQ(error_of(text + std::string(1, '\0') + "garbage"),
            "invalid JSON at line 1, column " + std::to_string(column) + ": a NUL byte");
  EXPECT_EQ(error_of("{\n  \"format\": \"motion-doodle\"" + std::string(1, '\0') + "}"),
            "invalid JSON at line 2, column 28: a NUL byte");
}

TEST(JsonText, ADumpOfBytesThatAreNotUtf8IsValidUtf8) {
  nlohmann::json value = {{"message", std::string("walk\xff\xfe.json: bad")}};
  std::string text;
  ASSERT_NO_THROW(text = dump_json(value));
  EXPECT_EQ(text, "{\"message\":\"walk\xef\xbf\xbd\xef\xbf\xbd.json: bad\"}");
  EXPECT_TRUE(nlohmann::json::accept(text));
}

TEST(PrintableText, ControlCharactersAndBytesThatAreNotUtf8AreEscaped) {
  EXPECT_EQ(printable_line("walk.json: ok"), "walk.json: ok");
  EXPECT_EQ(printable_line("d\xc3\xa9j\xc3\xa0 \xe2\x86\x92 \xf0\x9f\x98\x80"), "d\xc3\xa9j\xc3\xa0 \xe2\x86\x92 \xf0\x9f\x98\x80");
  EXPECT_EQ(printable_line(std::string("a\nb\tc\rd") + std::string(1, '\0') + "e\x1b[31m\x7f"),
            "a\\nb\\tc\\rd\\x00e\\x1b[31m\\x7f");
  EXPECT_EQ(printable_line("\xff\xc3(\xe2\x82\xc0\x80\xed\xa0\x80"), "\\xff\\xc3(\\xe2\\x82\\xc0\\x80\\xed\\xa0\\x80");
  EXPECT_EQ(printable_line("\xc2\x85next"), "\\u0085next");
}

TEST(SketchFile, RejectsNonFiniteAndHugeValues) {
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[1e999,0,0]]]})"),
            "invalid JSON: number overflow parsing '1e999'");
  EXPECT_NE(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[NaN,0,0]]]})")
                .find("invalid JSON at line 1"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[0,1e300,0]]]})"),
            "motion[0][0]: y = 1e+300 is out of range (|y| <= 1e+06)");
}

TEST(SketchFile, SurvivesEmptyTruncatedAndDeepInput) {
  EXPECT_EQ(error_of(""), "empty file");
  EXPECT_EQ(error_of("  \n "), "empty file");
  EXPECT_NE(error_of(std::string(kValid).substr(0, 100)).find("invalid JSON at line"), std::string::npos);
  EXPECT_EQ(error_of("[1, 2]"), "a sketch file is a JSON object");
  std::string deep(200000, '[');
  EXPECT_EQ(error_of(deep), "nested 200000 levels deep (at most 64)");
  EXPECT_NE(error_of("\xff\xfe garbage"), "(no error)");
}

TEST(SketchFile, ReadsAMillionPoints) {
  std::string text = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[)";
  for (int i = 0; i < 1000000; ++i) {
    if (i) text += ',';
    text += "[" + std::to_string(i * 1e-4) + ",0.1," + std::to_string(i * 1e-3) + "]";
  }
  text += "]]}";
  auto sketch = parse_sketch(text);
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->motion[0].size(), 1000000u);
  SketchLimits tight;
  tight.max_points = 1000;
  auto limited = parse_sketch(text, tight);
  ASSERT_FALSE(limited);
  // Far more arrays than the points allowed: refused by the scan before any of it is parsed.
  EXPECT_EQ(limited.error().text(), "1000004 arrays and objects (a sketch has at most 1000 points and 100000 strokes)");
  tight.max_points = 999999;
  limited = parse_sketch(text, tight);
  ASSERT_FALSE(limited);
  EXPECT_EQ(limited.error().text(), "motion[0][999999]: too many points (more than 999999)");
}

// A few megabytes of "[]" once cost the DOM reader some fifty times their size (and, under a
// memory limit, an abort in nlohmann's destructor): arrays that hold no numbers are strokes, and
// a file of more than a sketch can have is refused by a scan, before anything is built.
TEST(SketchFile, MillionsOfEmptyArraysAreRefusedBeforeTheyAreParsed) {
  std::string empties;
  for (int i = 0; i < 4000000; ++i) empties += i ? ",[]" : "[]";
  for (std::string head : {R"({"format":"motion-doodle","version":1,)",
                           R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},)"}) {
    for (std::string key : {"motion", "extra"})
      EXPECT_EQ(error_of(head + "\"" + key + "\":[" + empties + "]}"),
                "4000001 strokes or other arrays holding no numbers (a sketch has at most 100000 strokes)")
          << head << key;
  }
  std::string hundred_thousand_strokes = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[)";
  for (int i = 0; i < 100000; ++i) hundred_thousand_strokes += (i ? ",[[0,0," : "[[0,0,") + std::to_string(i) + "]]";
  auto sketch = parse_sketch(hundred_thousand_strokes + "]}");
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->motion.size(), 100000u);
}

// Strings and numbers cost the DOM fifty and sixteen bytes each for a few bytes of text: more
// than a sketch may hold are refused before the DOM is built, and a sketch at the limits is read.
TEST(SketchFile, MillionsOfStringsOrNumbersAreRefusedBeforeTheyAreParsed) {
  const std::string head = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"extra":[)";
  std::string strings = head;
  for (int i = 0; i < 3000000; ++i) strings += i ? ",\"\"" : "\"\"";
  EXPECT_EQ(error_of(strings + "]}"), "3000007 strings and keys (a sketch holds at most 2000000)");
  std::string numbers = head;
  for (int i = 0; i < 17000000; ++i) numbers += i ? ",0" : "0";
  EXPECT_EQ(error_of(numbers + "]}"),
            "at least 17000003 values (a sketch has at most 5000000 points of three numbers and 100000 strokes)");
  // Five thousand strokes of a thousand points each: as many numbers as a long doodle has.
  std::string doodle = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[)";
  for (int s = 0; s < 5000; ++s) {
    doodle += s ? ",[" : "[";
    for (int p = 0; p < 1000; ++p) doodle += (p ? ",[" : "[") + std::to_string(p) + ",0," + std::to_string(s * 1000 + p) + "]";
    doodle += "]";
  }
  auto sketch = parse_sketch(doodle + "]}");
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_EQ(sketch->motion.size(), 5000u);
}

// Brackets inside strings are text, however the strings escape their quotes and backslashes: a
// name full of "[]" is not a stroke, and a string ending in an escaped backslash ends there.
TEST(SketchFile, BracketsInStringsAreNotCountedAsArrays) {
  std::string brackets;
  for (int i = 0; i < 200000; ++i) brackets += "[]";
  for (std::string name : {brackets, "\\\"" + brackets, brackets + "\\\\"}) {
    std::string text = R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"note":")" + name +
                       R"(","motion":[[[0,0,0],[1,0,0.5]]]})";
    auto sketch = parse_sketch(text);
    ASSERT_TRUE(sketch) << sketch.error().text();
    EXPECT_EQ(sketch->motion.size(), 1u);
  }
  // After a string that ends in an escaped backslash, brackets count again.
  std::string empties;
  for (int i = 0; i < 200000; ++i) empties += i ? ",[]" : "[]";
  EXPECT_EQ(error_of(R"({"format":"motion-doodle","version":1,"note":"\\","extra":[)" + empties + "]}"),
            "200001 strokes or other arrays holding no numbers (a sketch has at most 100000 strokes)");
}

// Arrays of one number each are not strokes but cost the DOM as much: more arrays than points and
// strokes a sketch may have are refused by the same scan.
TEST(SketchFile, MoreArraysThanPointsAndStrokesAreRefusedBeforeTheyAreParsed) {
  std::string text = R"({"format":"motion-doodle","version":1,"extra":[)";
  for (int i = 0; i < 5200000; ++i) text += i ? ",[0]" : "[0]";
  EXPECT_EQ(error_of(text + "]}"),
            "5200002 arrays and objects (a sketch has at most 5000000 points and 100000 strokes)");
}

TEST(SketchFile, FileErrorsNameTheFile) {
  auto missing = read_sketch_file("/nonexistent/sketch.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().text(), "/nonexistent/sketch.json: cannot open file");
  auto directory = read_sketch_file("/tmp");
  ASSERT_FALSE(directory);
  EXPECT_EQ(directory.error().text(), "/tmp: is a folder, not a sketch file");
  // A FIFO would block the reader forever.
  std::string fifo = (std::filesystem::temp_directory_path() / ("doodle-fifo-" + std::to_string(::getpid()))).string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto pipe = read_sketch_file(fifo);
  std::filesystem::remove(fifo);
  ASSERT_FALSE(pipe);
  EXPECT_NE(pipe.error().text().find("not a regular file"), std::string::npos) << pipe.error().text();
}

TEST(SketchFile, SaveIsAtomicAndReadsBack) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("doodle-save-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string path = (dir / "sketch.json").string();
  auto sketch = parse_sketch(kValid);
  ASSERT_TRUE(sketch);
  ASSERT_TRUE(save_sketch_file(path, *sketch));
  auto back = read_sketch_file(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, *sketch);
  size_t entries = 0;
  for (auto& entry : fs::directory_iterator(dir)) (void)entry, ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary file is left behind";
  auto refused = save_sketch_file((dir / "no/such/dir/x.json").string(), *sketch);
  EXPECT_FALSE(refused);
  fs::remove_all(dir);
}

// Random mutations of valid files (byte flips, truncations, insertions of JSON punctuation and
// extreme numbers) for a bounded time: the reader must always return, with a value or an error.
TEST(SketchFileFuzz, RandomMutationsNeverCrash) {
  auto rng = test::seeded_rng(20261213);
  const std::string seeds[] = {kValid,
                               R"({"format":"motion-doodle","version":1,"character":{"strokes":[[[0,0],[1,1]],[[2,2,0.5]]]},"motion":[[[0,0,0]]]})"};
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::fuzz_seconds(3));
  size_t runs = 0, accepted = 0;
  while (std::chrono::steady_clock::now() < deadline && runs < 200000) {
    std::string text = test::mutate(seeds[rng() % 2], rng);
    auto result = parse_sketch(text);
    if (result) {
      ++accepted;
      // Whatever is accepted must survive a round trip.
      auto again = parse_sketch(write_sketch(*result));
      ASSERT_TRUE(again) << again.error().text();
    } else {
      ASSERT_FALSE(result.error().message.empty());
    }
    ++runs;
  }
  EXPECT_GT(runs, 1000u);
  std::printf("fuzz: %zu mutated files, %zu accepted\n", runs, accepted);
}

// The reader reads plain motion points by hand and everything else with the DOM; whatever the
// text, the result must be the one the DOM reader alone gives: the same sketch or the same message.
void expect_read_as_by_the_dom(const std::string& text, const SketchLimits& limits = {}) {
  auto fast = parse_sketch(text, limits);
  auto dom = detail::parse_sketch_with_dom(text, limits);
  ASSERT_EQ(bool(fast), bool(dom)) << text.substr(0, 400) << "\n"
                                   << (fast ? dom.error().text() : fast.error().text());
  if (fast) {
    EXPECT_EQ(*fast, *dom) << text.substr(0, 400);
    for (size_t i = 0; i < fast->motion.size(); ++i)
      for (size_t k = 0; k < fast->motion[i].size(); ++k)  // == takes -0.0 for 0: the bits must agree
        ASSERT_EQ(std::signbit(fast->motion[i][k].x), std::signbit(dom->motion[i][k].x)) << text.substr(0, 400);
  } else {
    EXPECT_EQ(fast.error().text(), dom.error().text());
  }
}

std::string sketch_with_motion(const std::string& motion, const std::string& more = "") {
  return R"({"format":"motion-doodle","version":1,"character":{"preset":"human"},"motion":)" + motion + more + "}";
}

TEST(SketchFile, NumbersInAnyJsonSpellingReadAsTheDomReadsThem) {
  for (const char* x : {"0", "-0", "-0.0", "1", "-12", "0.5", "1e-3", "1E+2", "-2.5e-1", "123456789012345678",
                        "0.1000000000000000055511151231257827", "4.9406564584124654e-324", "1e-400",
                        "999999.99999999999", "1000000.0000000001", "2.2250738585072011e-308", "1e0", "00", "01",
                        "1.", ".5", "+1", "-", "1e", "1e+", "0x10", "Infinity", "1234567890123456789012"})
    expect_read_as_by_the_dom(sketch_with_motion(std::string("[[[") + x + ",0,0],[0," + x + ",1]]]"));
  auto rng = test::seeded_rng(977);
  std::uniform_real_distribution<double> value(-1.2e6, 1.2e6);
  std::uniform_int_distribution<int> digits(1, 17);
  for (int i = 0; i < 2000; ++i) {
    char number[64];
    std::snprintf(number, sizeof number, i % 2 ? "%.*g" : "%.*e", digits(rng), value(rng) * std::pow(10.0, -(i % 9)));
    expect_read_as_by_the_dom(sketch_with_motion(std::string("[[[") + number + ",0,0]]]"));
  }
}

TEST(SketchFile, AnyLayoutAroundTheMotionReadsAsTheDomReadsIt) {
  const std::string cases[] = {
      sketch_with_motion(" [ [ [ 0 , 0 , 0 ] ,\n\t[ 1 , 1 , 1 ] ] , [ ] , [[2,2,2]] ] "),
      sketch_with_motion("[]", R"(,"editor":{"zoom":2,"list":[1,"]",{"a":"}"}]},"author":"d\u00e9j\u00e0 \"x\"")"),
      R"({"motion":[[[0,0,0]]],"character":{"strokes":[[[0,0],[1,1,2]]]},"version":1,"format":"motion-doodle"})",
      R"( {"format":"motion-doodle","version":1,"character":{"preset":"human"}} )",
      R"({"form\u0061t":"motion-doodle","version":1,"character":{"preset":"human"},"motion":[[[0,0,0]]]})",
      sketch_with_motion("[[[0,0,0]]]", R"(,"motion":[])"),
      sketch_with_motion("[[[0,0,0]]]", R"(,"x":1,"x":2)"),
      sketch_with_motion("[[[0,0,0]]]", ",\"x\":\"\xff\""),
      sketch_with_motion("[[[0,0,0]]]", ",\"\xc3\xa9\":1"),
      sketch_with_motion("[[[0,0,0]]]", ",\"x\":" + std::string(63, '[') + std::string(63, ']')),  // 64 deep in all
      sketch_with_motion("[[[0,0,0]]]", ",\"x\":" + std::string(64, '[') + std::string(64, ']')),  // 65: too deep
      sketch_with_motion("[[[0,0,0]]]", ",\"scene\":\"s.json\""),
      sketch_with_motion("[[[0,0,1]],[[0,0,0.5]]]"),
      sketch_with_motion("[[[0,0,NaN]]]"),
      sketch_with_motion("[[[0,1e300,0]]]"),
      sketch_with_motion("[[[0,0]]]"),
      sketch_with_motion("[[[0,0,0,0]]]"),
      sketch_with_motion("[[[0,0,0]]"),
      sketch_with_motion("[[[0,0,0]]]", "}"),
      sketch_with_motion("[[[0,0,0]]]") + " x",
      sketch_with_motion("[[[0,0,0]]]") + std::string(1, '\0'),
  };
  for (const auto& text : cases) expect_read_as_by_the_dom(text);
  SketchLimits tight;
  tight.max_points = 2;
  expect_read_as_by_the_dom(R"({"format":"motion-doodle","version":1,"character":{"strokes":[[[0,0]]]},
                               "motion":[[[0,0,0],[1,1,1]]]})",
                            tight);
  tight.max_depth = 3;
  expect_read_as_by_the_dom(sketch_with_motion("[[[0,0,0]]]"), tight);
}

// As RandomMutationsNeverCrash, with the reader held to the DOM reader's answer on every mutation.
TEST(SketchFileFuzz, MutatedFilesReadAsTheDomReadsThem) {
  auto rng = test::seeded_rng(20261221);
  std::string long_motion = "[[";
  for (int i = 0; i < 40; ++i) long_motion += (i ? ",[" : "[") + std::to_string(i * 0.01) + ",-0.5e-1," + std::to_string(i) + "]";
  const std::string seeds[] = {kValid, sketch_with_motion(long_motion + "],[]]", R"(,"editor":{"a":[1,{"b":"]"}]})")};
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::fuzz_seconds(2));
  size_t runs = 0;
  while (std::chrono::steady_clock::now() < deadline && runs < 100000) {
    expect_read_as_by_the_dom(test::mutate(seeds[rng() % 2], rng));
    if (HasFatalFailure()) return;
    ++runs;
  }
  EXPECT_GT(runs, 1000u);
}

}  // namespace
}  // namespace doodle
