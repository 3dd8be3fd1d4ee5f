// Generated-corpus tests of character inference: hundreds of random well-drawn characters must be
// labelled right with joints near the truth; the paper's failure cases must fail, never mislabel.
#include <doodle/character.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "character_generator.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

struct CorpusFigures {
  int total = 0, labelled_right = 0, refused = 0, mislabelled = 0;
  std::vector<double> contract_joint_errors;  // per joint, fraction of height
  std::map<std::string, double> worst;        // per joint name
  std::vector<std::string> problems;          // descriptions of what went wrong
};

// CONTRACT's joints: these are held to the 5 % bound; the free ends are only reported.
bool is_contract_joint(const std::string& name) {
  return name == "neck" || name == "shoulder" || name == "elbow" || name == "hip" || name == "knee" || name == "ankle";
}

CorpusFigures run_corpus(CharacterKind kind, int count, uint64_t seed) {
  auto rng = test::seeded_rng(seed);
  CorpusFigures figures;
  for (int n = 0; n < count; ++n) {
    test::GeneratedCharacter c = test::generate_character(rng, kind);
    ++figures.total;
    auto skeleton = infer_skeleton(kind, c.strokes);
    if (!skeleton) {
      ++figures.refused;
      figures.problems.push_back("refused: " + skeleton.error().text() + " [" + c.description + "]");
      continue;
    }
    if (skeleton->link_labels != c.labels) {
      ++figures.mislabelled;
      figures.problems.push_back("MISLABELLED [" + c.description + "]");
      continue;
    }
    ++figures.labelled_right;
    for (auto [name, error] : test::joint_errors(c, *skeleton)) {
      figures.worst[name] = std::max(figures.worst[name], error);
      if (is_contract_joint(name)) {
        figures.contract_joint_errors.push_back(error);
        if (error > 0.05)
          figures.problems.push_back(name + " off by " + std::to_string(100 * error) + " % [" + c.description + "]");
      }
    }
    EXPECT_EQ(skeleton->annotation_links.size(), c.annotation_links.size());
    for (size_t k = 0; k < c.annotation_links.size() && k < skeleton->annotation_links.size(); ++k)
      EXPECT_EQ(skeleton->link_labels[size_t(skeleton->annotation_links[k])], c.annotation_links[k])
          << "annotation " << k << " of [" << c.description << "]";
  }
  return figures;
}

void print(const char* what, CorpusFigures& f) {
  std::vector<double>& e = f.contract_joint_errors;
  std::sort(e.begin(), e.end());
  double median = e.empty() ? 0 : e[e.size() / 2];
  double p95 = e.empty() ? 0 : e[size_t(0.95 * double(e.size() - 1))];
  double max = e.empty() ? 0 : e.back();
  std::printf("[ corpus   ] %s: %d characters, labels right %.1f %%, refused %d, mislabelled %d\n", what, f.total,
              100.0 * f.labelled_right / f.total, f.refused, f.mislabelled);
  std::printf("[ corpus   ] %s: contract joint error (%% of height) median %.2f, p95 %.2f, max %.2f\n", what,
              100 * median, 100 * p95, 100 * max);
  std::printf("[ corpus   ] %s: worst per joint (%%):", what);
  for (auto& [name, worst] : f.worst) std::printf(" %s %.1f", name.c_str(), 100 * worst);
  std::printf("\n");
  for (size_t k = 0; k < f.problems.size() && k < 12; ++k) std::printf("[ corpus   ]   %s\n", f.problems[k].c_str());
}

TEST(CharacterCorpus, GeneratedHumansAreLabelledWithJointsNearTheTruth) {
  CorpusFigures f = run_corpus(CharacterKind::human, 300, 20040808);
  print("human", f);
  EXPECT_EQ(f.mislabelled, 0) << "a wrong skeleton must never be reported as a success";
  EXPECT_GE(f.labelled_right, int(0.97 * f.total));
  for (double e : f.contract_joint_errors) ASSERT_LE(e, 0.05);
}

TEST(CharacterCorpus, GeneratedMechbotsAreLabelledWithJointsNearTheTruth) {
  CorpusFigures f = run_corpus(CharacterKind::mechbot, 150, 1142004);
  print("mechbot", f);
  EXPECT_EQ(f.mislabelled, 0);
  EXPECT_GE(f.labelled_right, int(0.97 * f.total));
  for (double e : f.contract_joint_errors) ASSERT_LE(e, 0.05);
}

// Runs a generator of a known failure case: every sketch must be refused with advice to redraw.
void expect_all_refused(const char* what, test::GeneratedCharacter (*generate)(std::mt19937_64&,
                                                                                const test::CharacterGeneratorOptions&),
                        uint64_t seed) {
  auto rng = test::seeded_rng(seed);
  int refused = 0;
  const int count = 60;
  for (int n = 0; n < count; ++n) {
    test::GeneratedCharacter c = generate(rng, {});
    auto skeleton = infer_skeleton(CharacterKind::human, c.strokes);
    EXPECT_FALSE(skeleton.ok()) << "accepted [" << c.description << "]"
                                << (skeleton && skeleton->link_labels == c.labels ? " (labels right)" : " (WRONG labels)");
    if (!skeleton) {
      ++refused;
      EXPECT_NE(skeleton.error().message.find("redraw"), std::string::npos) << skeleton.error().text();
    }
  }
  std::printf("[ corpus   ] %s: %d of %d refused\n", what, refused, count);
}

// Paper 3.1: "the algorithm can fail if the arms are sketched in a downwards pose parallel to the
// torso, or if ... the hands are located close to the head". Failing is right; mislabelling is not.
TEST(CharacterCorpus, ArmsHangingAlongTheTorsoAreRefused) {
  expect_all_refused("arms along the torso", test::generate_arms_parallel_case, 7);
}

TEST(CharacterCorpus, HandTouchingTheHeadIsRefused) {
  expect_all_refused("hand on the head", test::generate_hand_on_head_case, 8);
}

}  // namespace
}  // namespace doodle
