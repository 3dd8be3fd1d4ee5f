// Token regular expressions: the dialect, whole-word matching, prefix viability, refusals, and
// linear time on patterns that make backtracking engines explode.
#include <doodle/token_regex.hpp>
#include <gtest/gtest.h>

namespace doodle {
namespace {

TokenRegex compiled(const char* pattern) {
  auto regex = TokenRegex::compile(pattern);
  EXPECT_TRUE(regex) << pattern << ": " << (regex ? "" : regex.error().text());
  return regex ? regex.value() : TokenRegex{};
}

TEST(TokenRegex, MatchesWholeWordsOnly) {
  auto arc = compiled("ab");
  EXPECT_TRUE(arc.full_match("ab"));
  EXPECT_FALSE(arc.full_match("a"));
  EXPECT_FALSE(arc.full_match("abb"));
  EXPECT_FALSE(arc.full_match(""));
}

TEST(TokenRegex, LoopsClassesAndAlternation) {
  auto flip = compiled("a(ba)+b");
  EXPECT_TRUE(flip.full_match("abab"));
  EXPECT_TRUE(flip.full_match("abababab"));
  EXPECT_FALSE(flip.full_match("ab"));
  EXPECT_FALSE(flip.full_match("aabb"));
  auto vee = compiled("[efg][efg]");
  EXPECT_TRUE(vee.full_match("ef"));
  EXPECT_TRUE(vee.full_match("gg"));
  EXPECT_FALSE(vee.full_match("ab"));
  auto negated = compiled("[^h]+");
  EXPECT_TRUE(negated.full_match("abef"));
  EXPECT_FALSE(negated.full_match("ahb"));
  auto either = compiled("ab|h+|g?e");
  EXPECT_TRUE(either.full_match("ab"));
  EXPECT_TRUE(either.full_match("hhh"));
  EXPECT_TRUE(either.full_match("e"));
  EXPECT_TRUE(either.full_match("ge"));
  EXPECT_FALSE(either.full_match("gge"));
  auto any = compiled("a.*b");
  EXPECT_TRUE(any.full_match("ab"));
  EXPECT_TRUE(any.full_match("ahhhgb"));
}

TEST(TokenRegex, CountedRepeats) {
  auto two_to_three = compiled("(ab){2,3}");
  EXPECT_FALSE(two_to_three.full_match("ab"));
  EXPECT_TRUE(two_to_three.full_match("abab"));
  EXPECT_TRUE(two_to_three.full_match("ababab"));
  EXPECT_FALSE(two_to_three.full_match("abababab"));
  auto at_least = compiled("h{2,}");
  EXPECT_FALSE(at_least.full_match("h"));
  EXPECT_TRUE(at_least.full_match("hhhhhhh"));
  auto exactly = compiled("g{3}");
  EXPECT_TRUE(exactly.full_match("ggg"));
  EXPECT_FALSE(exactly.full_match("gg"));
}

TEST(TokenRegex, PrefixViabilityForEarlyCommit) {
  auto flip = compiled("a(ba)+b");
  EXPECT_TRUE(flip.can_extend("a"));
  EXPECT_TRUE(flip.can_extend("abab"));  // another loop may follow
  EXPECT_FALSE(flip.can_extend("h"));
  auto arc = compiled("ab");
  EXPECT_FALSE(arc.can_extend("ab"));  // complete: nothing can follow
  EXPECT_TRUE(arc.can_extend(""));
}

TEST(TokenRegex, RefusesBrokenExpressionsWithTheirPlace) {
  for (const char* bad : {"(ab", "ab)", "[ab", "[]", "a{2", "a{3,1}", "a{99}", "*a", "a|*", "a1", ""}) {
    auto regex = TokenRegex::compile(bad);
    EXPECT_FALSE(regex) << bad;
    if (!regex) {
      EXPECT_FALSE(regex.error().message.empty());
    }
  }
  auto regex = TokenRegex::compile("a(b");
  ASSERT_FALSE(regex);
  EXPECT_EQ(regex.error().text(), "expression \"a(b\" at 3: missing ')'");
  EXPECT_FALSE(TokenRegex::compile(std::string(300, 'a')));
  EXPECT_FALSE(TokenRegex::compile("((((a{16}){16}){16}){16})")) << "state explosion is refused";
}

// (a*)*b against a long run of a's is exponential for backtracking matchers; here it is linear.
TEST(TokenRegex, LinearOnPathologicalPatterns) {
  auto evil = compiled("(a*)*(a|aa)*b");
  std::string word(20000, 'a');
  // A backtracking engine would not return from this within the age of the universe.
  EXPECT_FALSE(evil.full_match(word));
  EXPECT_TRUE(evil.full_match(word + "b"));
}

}  // namespace
}  // namespace doodle
