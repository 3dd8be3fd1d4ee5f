// The editor's bounded message log.
#include "app/model/event_log.hpp"

#include <chrono>
#include <iostream>

namespace doodle::editor {

namespace {
const auto kStart = std::chrono::steady_clock::now();
}

void EventLog::add(LogLevel level, std::string text) {
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - kStart).count();
  if (level == LogLevel::error) std::cerr << "doodle: " << text << "\n";
  entries_.push_back({t, level, std::move(text)});
  while (entries_.size() > max_entries) entries_.pop_front();
}

}  // namespace doodle::editor
