// The table of named vocabulary thresholds (name, meaning, sensible range, accessors).
#pragma once
#include <doodle/vocabulary.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace doodle {

struct ThresholdInfo {
  std::string name, doc;
  double min = 0, max = 1;  // the range a slider offers; loading accepts only values inside
  std::function<double(const Vocabulary&)> get;
  std::function<void(Vocabulary&, double)> set;
};

const std::vector<ThresholdInfo>& threshold_table();
const ThresholdInfo* find_threshold(const std::string& name);
std::map<std::string, double> threshold_values(const Vocabulary& vocabulary);

// Thresholds whose meaning orders them and whose ranges overlap: `lower` must not exceed `upper`
// (a step is higher than a stroke along the ground and lower than the jump line; a flight's
// least gravity is no more than its most), else a gesture between them would be both, or neither.
struct ThresholdOrder {
  const char* lower;
  const char* upper;
  const char* why;
};
const std::vector<ThresholdOrder>& threshold_orders();
// The pairs that `vocabulary` has out of order.
std::vector<const ThresholdOrder*> misordered_thresholds(const Vocabulary& vocabulary);

}  // namespace doodle
