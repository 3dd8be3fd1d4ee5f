// Token regular expressions: a tiny regex dialect over token symbols, compiled to a Thompson NFA
// and run by state-set simulation, so matching is linear in the input whatever the pattern.
#pragma once
#include <doodle/diagnostics.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace doodle {

// Syntax: symbols (any letter), '.', classes [abe] and [^h], groups ( ), alternation |,
// quantifiers * + ? {n} {n,} {n,m} (m <= 16). Whole-word matching.
class TokenRegex {
 public:
  static Result<TokenRegex> compile(std::string_view pattern);
  bool full_match(std::string_view word) const;
  // True when some continuation of `prefix` could still match (used to commit early).
  bool can_extend(std::string_view prefix) const;
  const std::string& pattern() const { return pattern_; }

  struct State {
    enum Kind : uint8_t { symbol, split, match } kind = match;
    uint64_t symbols_lo = 0, symbols_hi = 0;  // accepted byte set for `symbol` states (ASCII)
    int next = -1, alt = -1;
  };

 private:
  std::string pattern_;
  std::vector<State> states_;
  int start_ = -1;
  // stack: scratch shared by the closures of one run (one allocation per run, not per state).
  void closure(std::vector<int>& set, std::vector<uint32_t>& mark, std::vector<int>& stack, uint32_t stamp,
               int s) const;
  std::vector<int> run(std::string_view word) const;
};

}  // namespace doodle
