// Errors as values: every loader and stage that can fail returns a Result carrying a Diagnostic
// with a location (file, JSON path, stroke/point, token span) that the CLI and the editor print.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace doodle {

struct Diagnostic {
  std::string where;    // "character.strokes[3][12]", "plugins/locomotion.so", "" when global
  std::string message;  // "not a number"
  // "where: message", or just the message when there is no location.
  std::string text() const { return where.empty() ? message : where + ": " + message; }
};

// A value or a Diagnostic. Small on purpose: std::expected is not in C++20.
template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Diagnostic error) : state_(std::move(error)) {}
  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  const Diagnostic& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Diagnostic> state_;
};

inline Diagnostic make_error(std::string where, std::string message) {
  return Diagnostic{std::move(where), std::move(message)};
}

}  // namespace doodle
