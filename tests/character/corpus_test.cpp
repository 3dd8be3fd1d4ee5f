// Generated-corpus tests of character inference: hundreds of random well-drawn characters must be
// labelled right with joints near the truth; the paper's failure cases must fail, never mislabel.
#include <doodle/character.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// The joints of docs/contract.md: these are held to the 5 % bound; the free ends are only reported.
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

// Stick figures as people draw them with a mouse: every link one open line, the head a circle
// resting on (or just touching) the torso's end, the arm starting just under the neck so that its
// top may touch the head too, the forearm hanging, bent or raised. hand_on_head moves the hand
// onto the head: the paper's failure case drawn the same way.
test::GeneratedCharacter stick_figure(std::mt19937_64& rng, bool hand_on_head) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto dir = [](double degrees) { return Vec2{std::cos(degrees * kPi / 180), std::sin(degrees * kPi / 180)}; };
  auto distance_to_segment = [](Vec2 p, Vec2 a, Vec2 b) {
    Vec2 ab = b - a;
    double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
  };
  while (true) {
    const double H = uniform(0.5, 3.0);
    const double torso = uniform(0.28, 0.36) * H, radius = uniform(0.05, 0.10) * H;
    const double upper_arm = uniform(0.14, 0.20) * H, lower_arm = uniform(0.13, 0.19) * H;
    const double thigh = uniform(0.20, 0.26) * H, shin = uniform(0.20, 0.25) * H, foot = uniform(0.10, 0.14) * H;
    const double lean = uniform(-10, 10), head_deg = 90 + lean + uniform(-15, 15);
    const Vec2 hip{uniform(-2, 2), 0.55 * H};
    const Vec2 neck = hip + torso * dir(90 + lean);
    const Vec2 head_centre = neck + (radius + uniform(-0.01, 0.01) * H) * dir(head_deg);
    const Vec2 shoulder = neck - uniform(0.0, 0.15) * torso * dir(90 + lean);
    const double arm_deg = -90 + lean + uniform(15, 100);
    const Vec2 elbow = shoulder + upper_arm * dir(arm_deg);
    Vec2 wrist = elbow + lower_arm * dir(arm_deg + uniform(0, 90));
    if (hand_on_head) {
      Vec2 target = head_centre + uniform(0.0, 0.6) * radius * dir(head_deg - 90);
      wrist = target;
    }
    const double thigh_deg = -90 + uniform(-5, 25), shin_deg = thigh_deg - uniform(0, 35);
    const Vec2 knee = hip + thigh * dir(thigh_deg), ankle = knee + shin * dir(shin_deg);
    const Vec2 toe = ankle + foot * dir(uniform(-8, 8));
    // The figure the rule asks for: the hand and the forearm clear of the body and the head.
    if (!hand_on_head && (glm::length(wrist - head_centre) < radius + 0.08 * H ||
                          distance_to_segment(wrist, hip, neck) < 0.08 * H ||
                          distance_to_segment(wrist, hip, knee) < 0.08 * H ||
                          distance_to_segment(elbow, hip, neck) < 0.04 * H))
      continue;
    if (hand_on_head && glm::length(wrist - elbow) < 0.08 * H) continue;
    const double jitter = 0.0015 * H;
    std::normal_distribution<double> noise(0.0, jitter);
    auto line = [&](Vec2 a, Vec2 b) {
      // Stops a little short of the joint or reaches a little past it at each end.
      Vec2 d = glm::normalize(b - a);
      Vec2 from = a - uniform(-0.01, 0.02) * H * d, to = b + uniform(-0.01, 0.02) * H * d;
      Polyline points;
      const int count = 20 + int(uniform(0, 20));
      for (int k = 0; k <= count; ++k) points.push_back(from + (to - from) * (double(k) / count) + Vec2{noise(rng), noise(rng)});
      if (uniform(0, 1) < 0.5) std::reverse(points.begin(), points.end());
      return points;
    };
    auto circle = [&](Vec2 centre, double r) {
      Polyline points;
      const double start = uniform(0, 2 * kPi), turn = uniform(0.95, 1.15) * (uniform(0, 1) < 0.5 ? -1 : 1);
      for (int k = 0; k <= 60; ++k) {
        double a = start + turn * 2 * kPi * k / 60;
        points.push_back(centre + r * Vec2{std::cos(a), std::sin(a)} + Vec2{noise(rng), noise(rng)});
      }
      return points;
    };
    struct Part {
      LinkLabel label;
      Polyline stroke;
    };
    std::vector<Part> parts = {{LinkLabel::head, circle(head_centre, radius)},
                               {LinkLabel::torso, line(hip, neck)},
                               {LinkLabel::upper_arm, line(shoulder, elbow)},
                               {LinkLabel::lower_arm, line(elbow, wrist)},
                               {LinkLabel::upper_leg, line(hip, knee)},
                               {LinkLabel::lower_leg, line(knee, ankle)},
                               {LinkLabel::foot, line(ankle, toe)}};
    std::shuffle(parts.begin(), parts.end(), rng);
    test::GeneratedCharacter c;
    c.kind = CharacterKind::human;
    for (Part& part : parts) {
      c.strokes.push_back(std::move(part.stroke));
      c.labels.push_back(part.label);
    }
    c.joints = {{"neck", neck}, {"shoulder", shoulder}, {"elbow", elbow}, {"hip", hip}, {"knee", knee}, {"ankle", ankle}};
    c.height = H;
    c.description = std::string("stick figure, shoulder ") + std::to_string(glm::length(shoulder - neck) / H) +
                    " H under the neck, arm at " + std::to_string(arm_deg - lean + 90) + " deg" +
                    (hand_on_head ? ", hand on the head" : "");
    return c;
  }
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

// Outlines are not the only way to draw: single lines and a circle for the head, the arm starting
// where the head sits on the torso.
TEST(CharacterCorpus, StickFiguresWithACircleHeadAreLabelledWithJointsNearTheTruth) {
  auto rng = test::seeded_rng(4122004);
  CorpusFigures f;
  for (int n = 0; n < 200; ++n) {
    test::GeneratedCharacter c = stick_figure(rng, false);
    ++f.total;
    auto skeleton = infer_skeleton(CharacterKind::human, c.strokes);
    if (!skeleton) {
      ++f.refused;
      f.problems.push_back("refused: " + skeleton.error().text() + " [" + c.description + "]");
      continue;
    }
    if (skeleton->link_labels != c.labels) {
      ++f.mislabelled;
      f.problems.push_back("MISLABELLED [" + c.description + "]");
      continue;
    }
    ++f.labelled_right;
    for (auto [name, error] : test::joint_errors(c, *skeleton)) {
      f.worst[name] = std::max(f.worst[name], error);
      f.contract_joint_errors.push_back(error);
      if (error > 0.05) f.problems.push_back(name + " off by " + std::to_string(100 * error) + " % [" + c.description + "]");
    }
  }
  print("stick figure", f);
  EXPECT_EQ(f.mislabelled, 0);
  EXPECT_GE(f.labelled_right, int(0.97 * f.total));
  for (double e : f.contract_joint_errors) EXPECT_LE(e, 0.05);
}

// The same stick figures with the hand on the head: still the paper's failure case.
TEST(CharacterCorpus, StickFiguresWithTheHandOnTheHeadAreRefused) {
  auto rng = test::seeded_rng(4122005);
  int refused = 0;
  for (int n = 0; n < 60; ++n) {
    test::GeneratedCharacter c = stick_figure(rng, true);
    auto skeleton = infer_skeleton(CharacterKind::human, c.strokes);
    EXPECT_FALSE(skeleton.ok()) << "accepted [" << c.description << "]"
                                << (skeleton && skeleton->link_labels == c.labels ? " (labels right)" : " (WRONG labels)");
    if (!skeleton) ++refused;
  }
  std::printf("[ corpus   ] stick figure, hand on the head: %d of 60 refused\n", refused);
}

}  // namespace
}  // namespace doodle
