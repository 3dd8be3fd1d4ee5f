// A character inference failure as the editor tells it: strokes counted from 1, as people count
// them, and the strokes it names, for the canvas to highlight and offer to redraw. The SDK's
// Diagnostic counts from 0 (its `where` is a JSON path into the sketch file, "character.strokes[3]",
// and its messages use the same indices, "strokes 1, 2 and 4"), which stays right for the CLI.
#pragma once
#include <doodle/diagnostics.hpp>

#include <string>
#include <vector>

namespace doodle::editor {

struct StrokeProblem {
  std::string text;          // "Stroke 4: a second torso (the first is stroke 2)"
  std::vector<int> strokes;  // the strokes it names, 0-based, in the order named, each once
  int at = -1;               // the stroke its location is (the first of `strokes`), or -1
};

// Renumbers "character.strokes[i]" (and "[i][j]": "stroke i+1, point j+1") and the "stroke N" /
// "strokes N, M and K" of the message. Other locations are kept as they are.
StrokeProblem stroke_problem(const Diagnostic& diagnostic);

}  // namespace doodle::editor
