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

}  // namespace doodle
