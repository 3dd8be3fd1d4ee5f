// Where a render's RGBA frames go: ffmpeg encoding a video into a temporary beside OUT, or PNG
// files written by worker threads into a staging folder; each moved into place only when whole.
#pragma once
#include <doodle/output.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace doodle::output {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes the frame (top row first, RGBA); may swap its storage away. "" or what went wrong.
  virtual std::string write(std::vector<uint8_t>& rgba) = 0;
  // Everything written and moved into place; "" or what went wrong (then nothing is left).
  virtual std::string finish() = 0;
  // Stops and removes whatever was written; an earlier output stays as it was.
  virtual void abandon() = 0;
};

// ffmpeg (a path) encoding kind (mp4 or gif) at width x height and fps into OUT.partial-PID-N,
// renamed over `out` by finish() once it is on disk with every frame.
Result<std::unique_ptr<FrameSink>> start_video_sink(const std::string& ffmpeg, const std::string& out,
                                                    RenderOutput kind, int width, int height, double fps);

// frame_0000.png ... into `folder`, through a staging folder beside it.
Result<std::unique_ptr<FrameSink>> start_png_folder_sink(const std::string& folder, int width, int height);

// A frame (top row first, RGBA) as PNG bytes in memory, for the atomic writer (stb's own file
// writer does not check its writes, so it would not see a full disk). False when stb fails.
bool encode_png(const std::vector<uint8_t>& rgba, int width, int height, std::string& png);

}  // namespace doodle::output
