// What the editor derives from the document content: the vocabulary with the inspector's
// overrides, each stage of character inference (for the character panel), recognition with its
// traces, and the replay animation. Recomputed from the first stage a command made stale.
#pragma once
#include <doodle/pipeline.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/model/content.hpp"

namespace doodle::editor {

// Vocabularies as loaded from disk (plugins opened once); reload() forgets them.
class VocabularyLibrary {
 public:
  Result<std::shared_ptr<const Vocabulary>> get(const std::string& name_or_path);
  void reload();
  std::vector<std::string> available();  // list_vocabularies(), cached until reload()
  // The vocabularies read from disk since the last call, once each: what their plugins logged
  // goes to the log panel once, not at every recompute.
  std::vector<std::shared_ptr<const Vocabulary>> take_newly_loaded();

 private:
  std::map<std::string, std::shared_ptr<const Vocabulary>> loaded_;
  std::vector<std::shared_ptr<const Vocabulary>> newly_loaded_;
  std::map<std::string, Diagnostic> failed_;
  std::optional<std::vector<std::string>> names_;
};

// Character inference, stage by stage, as far as it got.
struct CharacterStages {
  CharacterKind kind = CharacterKind::human;
  int links_needed = 7;                // link strokes this kind is drawn with
  bool from_preset = false;
  std::string preset;
  std::vector<Polyline> strokes;       // links then annotations, sketch coordinates
  std::vector<LinkAxes> axes;          // stage 1, per link drawn so far
  std::vector<LinkJoint> joints;       // stage 2, once every link is drawn
  std::vector<LinkLabel> labels;       // stage 3, when it succeeded
  std::optional<Skeleton> skeleton;    // stage 4
  bool failed = false;                 // every link is drawn but inference failed
  std::string status;                  // one line for the user: what happened, what to do
  std::vector<int> culprits;           // the strokes a failure names (from 0), for the canvas to highlight
  int links_drawn() const { return int(std::min(strokes.size(), size_t(links_needed))); }
};

struct SceneState {
  std::shared_ptr<const Vocabulary> vocabulary;  // with the overrides applied; null when it failed
  std::string vocabulary_error;
  CharacterStages character;
  RecognitionThresholds thresholds;              // scaled for the character
  MotionPoints motion;
  Recognition recognition;
  std::optional<Animation> animation;            // replay timing; none without a skeleton
  std::string animation_error;
  // Milliseconds each stage took the last time it ran.
  double character_ms = 0, recognition_ms = 0, synthesis_ms = 0;
};

// Recomputes `state` from `content`, starting at `from` (earlier stages are kept).
void recompute(SceneState& state, const DocumentContent& content, VocabularyLibrary& library, Stage from);

// The vocabulary with content's threshold overrides applied (a copy; the library's stays as loaded).
std::shared_ptr<const Vocabulary> with_overrides(const Vocabulary& vocabulary,
                                                 const std::map<std::string, double>& overrides);

// Replay-timed animation of recognized motions; fails with the synthesis message.
Result<Animation> animate(const Skeleton& skeleton, const Vocabulary& vocabulary, const Recognition& recognition,
                          const MotionPoints& motion);

}  // namespace doodle::editor
