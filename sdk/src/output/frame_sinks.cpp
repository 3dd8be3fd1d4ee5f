// The frame sinks of a render: ffmpeg fed raw frames through its stdin (FedProgram, an argument
// vector, no shell), and PNG frames encoded on worker threads into a staging folder.
#include "output/frame_sinks.hpp"

#include <doodle/files.hpp>
#include <doodle/process.hpp>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace doodle::output {

namespace fs = std::filesystem;

bool encode_png(const std::vector<uint8_t>& rgba, int width, int height, std::string& png) {
  // Flat-coloured drawings compress better unfiltered, and skipping stb's per-row filter search
  // makes each frame nearly twice as fast to encode. Set once, before any worker thread encodes.
  static const bool unfiltered = (stbi_write_force_png_filter = 0, true);
  (void)unfiltered;
  png.clear();
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  return stbi_write_png_to_func(append, &png, width, height, 4, rgba.data(), width * 4) != 0;
}

namespace {

// A name no other render of this process or another one uses at the same time: "-PID-N".
std::string unique_suffix() {
  static std::atomic<unsigned> next{0};
  return "-" + std::to_string(::getpid()) + "-" + std::to_string(next++);
}

// Raw RGBA into ffmpeg's stdin, encoded into a temporary beside OUT that is renamed when complete.
class VideoSink : public FrameSink {
 public:
  static Result<std::unique_ptr<FrameSink>> start(const std::string& ffmpeg, const std::string& out, RenderOutput kind,
                                                  int width, int height, double fps) {
    if (auto replaceable = check_replaceable_file(out); !replaceable) return replaceable.error();
    std::unique_ptr<VideoSink> sink(new VideoSink());
    sink->out_ = out;
    // ffmpeg reads a name as a URL ("a:b.gif" names protocol "a", "file:sub/x.gif" is sub/x.gif)
    // or, from '-', as an option: it is given the partial as "file:" and an absolute path, so the
    // file it writes is the one renamed or removed here, whatever OUT is called.
    std::error_code error;
    fs::path absolute = fs::absolute(out, error);
    if (error) return make_error(out, "cannot find the output's folder: " + error.message());
    sink->partial_ = absolute.string() + ".partial" + unique_suffix();
    sink->ffprobe_ = find_on_path("ffprobe");
    char log_name[] = "/tmp/doodle-ffmpeg-XXXXXX";
    int log_fd = mkstemp(log_name);
    if (log_fd < 0) return make_error(out, "cannot create a temporary file for ffmpeg's messages");
    ::close(log_fd);
    sink->log_path_ = log_name;
    std::ostringstream rate;
    rate.precision(10);
    rate << fps;
    std::vector<std::string> argv = {
        ffmpeg,       "-hide_banner", "-nostdin", "-loglevel",
        "error",      "-y",           "-f",       "rawvideo",
        "-pix_fmt",   "rgba",         "-s",       std::to_string(width) + "x" + std::to_string(height),
        "-framerate", rate.str(),     "-i",       "pipe:0"};
    if (kind == RenderOutput::mp4) {
      for (const char* arg : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p",
                              "-movflags", "+faststart", "-f", "mp4"})
        argv.push_back(arg);
    } else {
      for (const char* arg : {"-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
                              "-loop", "0", "-f", "gif"})
        argv.push_back(arg);
    }
    argv.push_back("file:" + sink->partial_);
    auto program = FedProgram::start(argv, sink->log_path_);
    if (!program) {
      sink->abandon();
      return make_error(out, program.error().text());
    }
    sink->ffmpeg_ = std::move(program.value());
    return std::unique_ptr<FrameSink>(std::move(sink));
  }

  ~VideoSink() override { abandon(); }

  std::string write(std::vector<uint8_t>& rgba) override {
    ++frames_written_;
    if (ffmpeg_->write(rgba.data(), rgba.size())) return "";
    ffmpeg_->finish();
    return "ffmpeg stopped reading frames" + ffmpeg_says();
  }

  std::string finish() override {
    if (ffmpeg_->finish() != 0) {
      std::string why = "ffmpeg failed" + ffmpeg_says();
      abandon();
      return why;
    }
    // ffmpeg's exit status is not enough (a full disk during +faststart's second pass still
    // exits 0): the file must reach the disk and hold every frame before it replaces OUT.
    if (std::string problem = check_partial(); !problem.empty()) {
      abandon();
      return problem;
    }
    if (auto replaceable = check_replaceable_file(out_); !replaceable) {  // a FIFO made during the render
      abandon();
      return replaceable.error().message;
    }
    std::error_code error;
    fs::rename(partial_, out_, error);
    if (error) {
      std::string why = "cannot move the video into place: " + error.message();
      abandon();
      return why;
    }
    partial_.clear();
    abandon();  // only the log is left to remove
    return "";
  }

  void abandon() override {
    if (ffmpeg_) ffmpeg_->finish();
    std::error_code error;
    if (!partial_.empty()) fs::remove(partial_, error);
    if (!log_path_.empty()) fs::remove(log_path_, error);
    partial_.clear();
    log_path_.clear();
  }

 private:
  VideoSink() = default;
  // The last line ffmpeg wrote, as ": that line", or "".
  std::string ffmpeg_says() const {
    std::ifstream in(log_path_);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    return last.empty() ? "" : ": " + last;
  }
  // "" when the partial video is on disk with every frame, else what is wrong.
  std::string check_partial() const {
    int fd = ::open(partial_.c_str(), O_RDONLY);
    if (fd < 0) return "ffmpeg wrote no video";
    bool synced = ::fsync(fd) == 0;
    struct stat info {};
    bool sized = ::fstat(fd, &info) == 0 && info.st_size > 0;
    ::close(fd);
    if (!synced || !sized) return "the video did not reach the disk (disk full?)";
    if (ffprobe_.empty()) return "";  // ffmpeg without ffprobe: the exit status and the size must do
    std::string packets;
    int status = run_program({ffprobe_, "-v", "error", "-select_streams", "v:0", "-count_packets", "-show_entries",
                              "stream=nb_read_packets", "-of", "csv=p=0", "file:" + partial_},
                             false, [&](const std::string& line) { packets += line; });
    long counted = std::strtol(packets.c_str(), nullptr, 10);
    if (status != 0 || counted != long(frames_written_))
      return "the video is incomplete (" + std::to_string(counted) + " of " + std::to_string(frames_written_) +
             " frames readable; disk full?)";
    return "";
  }

  std::string out_, partial_, log_path_, ffprobe_;
  std::unique_ptr<FedProgram> ffmpeg_;
  size_t frames_written_ = 0;
};

// PNG frames frame_0000.png ... into a folder; encoding (the slow part) runs on worker threads.
class PngFolderSink : public FrameSink {
 public:
  static Result<std::unique_ptr<FrameSink>> start(const std::string& folder, int width, int height) {
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error))
      return make_error(folder, "is a file, not a folder for PNG frames");
    fs::path target = fs::path(folder).lexically_normal();
    if (target.filename().empty()) target = target.parent_path();
    fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    fs::create_directories(parent, error);
    // The frames are written into a staging folder beside the target and moved in only once all
    // are written: a failure leaves an earlier render's frames as they were.
    std::string pattern = (parent / ("." + target.filename().string() + ".partial-XXXXXX")).string();
    std::vector<char> staging(pattern.begin(), pattern.end());
    staging.push_back('\0');
    if (!::mkdtemp(staging.data()))
      return make_error(folder, std::string("cannot create a staging folder beside it: ") + std::strerror(errno));
    ::chmod(staging.data(), 0755);  // it may become the frames folder itself
    std::unique_ptr<PngFolderSink> sink(new PngFolderSink());
    sink->folder_ = target.string();
    sink->staging_ = staging.data();
    sink->width_ = width;
    sink->height_ = height;
    unsigned workers = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
    for (unsigned i = 0; i < workers; ++i) sink->workers_.emplace_back([s = sink.get()] { s->work(); });
    return std::unique_ptr<FrameSink>(std::move(sink));
  }

  ~PngFolderSink() override { abandon(); }

  std::string write(std::vector<uint8_t>& rgba) override {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < workers_.size() * 2 || !failure_.empty(); });
    if (!failure_.empty()) return failure_;
    std::vector<uint8_t> frame;
    if (!spare_.empty()) {
      frame = std::move(spare_.back());
      spare_.pop_back();
    }
    frame.swap(rgba);  // the caller renders into the spare buffer next
    queue_.push_back({next_index_++, std::move(frame)});
    ready_.notify_one();
    return "";
  }

  std::string finish() override {
    stop();
    if (failure_.empty()) failure_ = move_into_place();
    remove_staging();
    return failure_;
  }

  void abandon() override {
    stop();
    remove_staging();
  }

 private:
  struct Job {
    int index = 0;
    std::vector<uint8_t> rgba;
  };
  PngFolderSink() = default;

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || stopping_; });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      space_.notify_one();
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", job.index);
      std::string path = (fs::path(staging_) / name).string();
      std::string png;
      std::string problem;
      if (!encode_png(job.rgba, width_, height_, png)) {
        problem = "cannot encode " + std::string(name);
      } else if (auto written = write_file_atomically(path, png); !written) {
        problem = written.error().text();
      }
      std::lock_guard lock(mutex_);
      if (!problem.empty() && failure_.empty()) failure_ = problem;
      spare_.push_back(std::move(job.rgba));
      space_.notify_all();
    }
  }

  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    ready_.notify_all();
    for (auto& worker : workers_) worker.join();
    workers_.clear();
  }

  // Every frame is written: the earlier render's frame_*.png go, these come in. A new folder is
  // the staging folder renamed.
  std::string move_into_place() {
    std::error_code error;
    if (!fs::exists(folder_, error)) {
      fs::rename(staging_, folder_, error);
      if (error) return "cannot move the frames into " + folder_ + ": " + error.message();
      staging_.clear();
      return "";
    }
    // An earlier render's frames are set aside (into a folder of their own beside the staging
    // one) before the new ones move in, and put back if any move fails: the folder ends up with
    // the old frames or the new ones, never a mix or a part. Other files in it are left alone.
    static const std::regex frame_name(R"(frame_\d{4,}\.png)");
    std::string aside = staging_ + ".old";
    fs::create_directory(aside, error);
    if (error) return "cannot set the earlier frames aside: " + error.message();
    std::vector<std::string> old_frames, new_frames;
    for (const auto& entry : fs::directory_iterator(folder_, error))
      if (std::regex_match(entry.path().filename().string(), frame_name)) old_frames.push_back(entry.path().filename());
    for (const auto& entry : fs::directory_iterator(staging_, error)) new_frames.push_back(entry.path().filename());
    auto put_back = [&](size_t set_aside, size_t moved_in) {
      std::error_code ignored;
      for (size_t i = 0; i < moved_in; ++i) fs::remove(fs::path(folder_) / new_frames[i], ignored);
      for (size_t i = 0; i < set_aside; ++i)
        fs::rename(fs::path(aside) / old_frames[i], fs::path(folder_) / old_frames[i], ignored);
      fs::remove_all(aside, ignored);
    };
    for (size_t i = 0; i < old_frames.size(); ++i) {
      fs::rename(fs::path(folder_) / old_frames[i], fs::path(aside) / old_frames[i], error);
      if (error) {
        put_back(i, 0);
        return "cannot set the earlier frames aside: " + error.message();
      }
    }
    for (size_t i = 0; i < new_frames.size(); ++i) {
      fs::rename(fs::path(staging_) / new_frames[i], fs::path(folder_) / new_frames[i], error);
      if (error) {
        put_back(old_frames.size(), i);
        return "cannot move the frames into " + folder_ + ": " + error.message();
      }
    }
    fs::remove_all(aside, error);
    return "";
  }

  void remove_staging() {
    std::error_code error;
    if (!staging_.empty()) fs::remove_all(staging_, error);
    staging_.clear();
  }

  std::string folder_, staging_;
  int width_ = 0, height_ = 0;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<Job> queue_;
  std::vector<std::vector<uint8_t>> spare_;
  std::string failure_;
  bool stopping_ = false;
  int next_index_ = 0;
};

}  // namespace

Result<std::unique_ptr<FrameSink>> start_video_sink(const std::string& ffmpeg, const std::string& out,
                                                    RenderOutput kind, int width, int height, double fps) {
  return VideoSink::start(ffmpeg, out, kind, width, height, fps);
}

Result<std::unique_ptr<FrameSink>> start_png_folder_sink(const std::string& folder, int width, int height) {
  return PngFolderSink::start(folder, width, height);
}

}  // namespace doodle::output
