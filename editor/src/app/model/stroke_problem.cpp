// Character diagnostics renumbered for people (stroke_problem.hpp).
#include "app/model/stroke_problem.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace doodle::editor {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

void name_stroke(StrokeProblem& problem, int stroke) {
  if (std::find(problem.strokes.begin(), problem.strokes.end(), stroke) == problem.strokes.end())
    problem.strokes.push_back(stroke);
}

// The number at text[at] (digits; at most 9 of them, more is not an index), its end in `end`.
bool read_index(std::string_view text, size_t at, int& value, size_t& end) {
  end = at;
  value = 0;
  while (end < text.size() && is_digit(text[end]) && end - at < 9) value = value * 10 + (text[end++] - '0');
  return end > at && (end == text.size() || !is_digit(text[end]));
}

// "stroke 3" and "strokes 1, 2 and 4" in a message: each number one more, the strokes noted.
std::string renumber_message(std::string_view message, StrokeProblem& problem) {
  std::string out;
  size_t i = 0;
  while (i < message.size()) {
    size_t found = message.find("stroke", i);
    bool word_start = found != std::string_view::npos &&
                      (found == 0 || !std::isalnum(static_cast<unsigned char>(message[found - 1])));
    if (found == std::string_view::npos) break;
    size_t after = found + 6;
    if (after < message.size() && message[after] == 's') ++after;
    out.append(message.substr(i, after - i));
    i = after;
    if (!word_start || i >= message.size() || message[i] != ' ') continue;
    // A list of numbers: "N", "N and M", "N, M and K".
    size_t at = i + 1;
    int value = 0;
    size_t end = 0;
    while (read_index(message, at, value, end)) {
      out.append(message.substr(i, at - i));
      out += std::to_string(value + 1);
      name_stroke(problem, value);
      i = end;
      if (message.substr(i, 2) == ", ") at = i + 2;
      else if (message.substr(i, 5) == " and ") at = i + 5;
      else break;
      if (at >= message.size() || !is_digit(message[at])) break;
    }
  }
  out.append(message.substr(std::min(i, message.size())));
  return out;
}

}  // namespace

StrokeProblem stroke_problem(const Diagnostic& diagnostic) {
  StrokeProblem problem;
  std::string_view where = diagnostic.where, prefix = "character.strokes[";
  std::string place;
  int stroke = 0, point = 0;
  size_t end = 0;
  if (where.substr(0, prefix.size()) == prefix && read_index(where, prefix.size(), stroke, end) && end < where.size() &&
      where[end] == ']') {
    name_stroke(problem, stroke);
    problem.at = stroke;
    place = "stroke " + std::to_string(stroke + 1);
    std::string_view rest = where.substr(end + 1);
    size_t point_end = 0;
    if (rest.size() > 2 && rest[0] == '[' && read_index(rest, 1, point, point_end) && point_end + 1 == rest.size() &&
        rest[point_end] == ']')
      place += ", point " + std::to_string(point + 1);
    else if (!rest.empty())
      place = diagnostic.where;  // a path this does not know: as the SDK says it
  } else if (where != "character" && where != "character.strokes") {
    place = diagnostic.where;  // not about one stroke: as the SDK says it
  }
  std::string message = renumber_message(diagnostic.message, problem);
  problem.text = place.empty() ? message : place + ": " + message;
  // A sentence of ours starts with a capital; a location the SDK gave stays as it is written.
  if (!problem.text.empty() && (place.empty() || place.rfind("stroke ", 0) == 0)) problem.text[0] = char(std::toupper(static_cast<unsigned char>(problem.text[0])));
  return problem;
}

}  // namespace doodle::editor
