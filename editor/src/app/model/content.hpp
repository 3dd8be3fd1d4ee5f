// What the editor edits and undo/redo restores: the sketch file and the thresholds the inspector
// overrides. Commands are the only way panels change it.
#pragma once
#include <doodle/sketch.hpp>

#include <map>
#include <string>
#include <variant>

namespace doodle::editor {

// The document's content. The threshold overrides travel in the file under
// "editor": {"thresholds": {...}} (an extra key other readers preserve or ignore).
struct DocumentContent {
  SketchFile sketch;
  std::map<std::string, double> thresholds;  // name (threshold_table) -> value
  bool operator==(const DocumentContent&) const = default;
};

// A new document: the human vocabulary, the preset human, no motion yet.
DocumentContent default_content();
// To and from the sketch file form (docs/contract.md, "Sketch files"); from_file keeps unknown keys.
SketchFile to_file(const DocumentContent& content);
// A threshold override (the editor's "editor": {"thresholds": {...}}) that is not a number in the
// table's range is not taken, and listed in `problems` when given ("editor.thresholds.h_walk:
// 1e+300 is outside [0.05, 2]; the vocabulary's value is kept").
DocumentContent from_file(SketchFile sketch, std::vector<Diagnostic>* problems = nullptr);

// ---------------------------------------------------------------------------------------------
// Commands: every undoable change. A panel builds one and hands it to Document::apply.
// ---------------------------------------------------------------------------------------------
namespace edit {
struct AddMotionStroke { TimedStroke stroke; };     // appended to the doodle (t already sketch time)
// A link, or an annotation after the links. Drawn on a preset character, it is an annotation of
// the preset: the preset becomes its own link strokes (`preset_links`, which the Document fills
// in) with this stroke after them, bound to the nearest link as the paper does. A new character
// is started only by RedrawCharacter.
struct AddCharacterStroke {
  TimedStroke stroke;
  std::vector<TimedStroke> preset_links = {};
};
struct ClearMotion {};
struct RedrawCharacter {};                          // forget the character: draw the links anew
struct UsePresetCharacter { std::string preset; };  // "" = the vocabulary's own preset
struct SetThreshold { std::string name; double value = 0; };
struct ResetThresholds {};                          // drop every override
// A preset character follows the vocabulary: `preset` is the new vocabulary's preset (the
// Document fills it in); empty keeps the character as it is. use_preset: a sketched character is
// replaced by that preset in the same step (a human's strokes do not make a mech-bot). links: the
// new vocabulary's link strokes (the Document fills it in): a sketched character's strokes below it
// are links there, so none of them may stay marked to follow.
struct SetVocabulary {
  std::string name;
  std::string preset;
  bool use_preset = false;
  size_t links = 0;
};
struct RemoveLastCharacterStroke {};
// One stroke of a sketched character drawn again in its place (index from 0), so that the links
// keep their order and the annotations stay annotations.
struct ReplaceCharacterStroke { size_t index = 0; TimedStroke stroke; };
// An annotation of a sketched character (index from 0 into its strokes) set to follow its link
// with a lag (the sketch's character.follow), or to stay rigid (follows false). Stiffness and
// damping are clamped to their ranges (kFollowStiffnessRange, kFollowDampingRange).
struct SetAnnotationFollow {
  size_t index = 0;
  bool follows = true;
  double stiffness = kDefaultFollowStiffness;
  double damping = kDefaultFollowDamping;
};
// The whole doodle reshaped (a gesture's handle dragged, a timeline block stretched: see
// doodle_reshape.hpp); `what` names it in the Edit menu and keys the merging of one drag's steps.
struct ReplaceMotion {
  std::vector<TimedStroke> motion;
  std::string what = "reshape the doodle";
};
}  // namespace edit

using EditCommand = std::variant<edit::AddMotionStroke, edit::AddCharacterStroke, edit::ClearMotion,
                                 edit::RedrawCharacter, edit::UsePresetCharacter, edit::SetThreshold,
                                 edit::ResetThresholds, edit::SetVocabulary, edit::RemoveLastCharacterStroke,
                                 edit::ReplaceCharacterStroke, edit::ReplaceMotion, edit::SetAnnotationFollow>;

// "draw a motion stroke", "set h_walk": what the Edit menu's Undo/Redo items name.
std::string describe(const EditCommand& command);

// Which derived results a command invalidates, from the most to the least work.
enum class Stage { vocabulary = 0, character = 1, recognition = 2, none = 3 };
Stage first_stale_stage(const EditCommand& command);

// Applies a command to content; false when it changes nothing (then no undo step is recorded).
bool apply_to(DocumentContent& content, const EditCommand& command, std::string* problem);

}  // namespace doodle::editor
