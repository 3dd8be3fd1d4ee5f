// The log panel's messages: what loaded, what failed and why, timings. Kept bounded.
#pragma once
#include <deque>
#include <string>

namespace doodle::editor {

enum class LogLevel { info, warning, error };

struct LogEntry {
  double time = 0;  // seconds since the editor started
  LogLevel level = LogLevel::info;
  std::string text;
};

class EventLog {
 public:
  void add(LogLevel level, std::string text);
  void info(std::string text) { add(LogLevel::info, std::move(text)); }
  void warning(std::string text) { add(LogLevel::warning, std::move(text)); }
  void error(std::string text) { add(LogLevel::error, std::move(text)); }
  const std::deque<LogEntry>& entries() const { return entries_; }
  void clear() { entries_.clear(); }
  size_t max_entries = 1000;

 private:
  std::deque<LogEntry> entries_;
};

}  // namespace doodle::editor
