// `doodle render FILE -o OUT [--fps N] [--size WxH] [--camera auto|fit|follow] [--skeleton]`:
// the animation rendered headless (EGL, no display) into an .mp4 or .gif through ffmpeg's stdin,
// or into a folder of PNG frames written by worker threads; with `--onion N -o OUT.png`, one
// still of the whole motion with N ghost poses of the character along it.
#include <doodle/files.hpp>
#include <doodle/pipeline.hpp>
#include <doodle/process.hpp>
#include <doodle/render.hpp>
#include <doodle/synthesis.hpp>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <regex>
#include <spawn.h>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "cli/command.hpp"
#include "cli/scene_loading.hpp"
#include "headless.hpp"

extern char** environ;

namespace doodle::cli {

namespace {

// ---- Frame sinks: where rendered RGBA frames go ------------------------------------------------

// A frame (top row first, RGBA) as PNG bytes in memory, for the atomic writer (stb's own file
// writer does not check its writes, so it would not see a full disk). False when stb fails.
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

// Set by SIGINT/SIGTERM/SIGHUP: the frame loop stops and the sink removes what it wrote.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes the frame (top row first, RGBA); may swap its storage away. "" or what went wrong.
  virtual std::string write(std::vector<uint8_t>& rgba) = 0;
  // Everything written and closed; "" or what went wrong. On failure no partial video is left.
  virtual std::string finish() = 0;
  virtual void abandon() = 0;
};

// Raw RGBA into ffmpeg's stdin, encoded into a temporary beside OUT that is renamed when complete.
class FfmpegSink : public FrameSink {
 public:
  static Result<std::unique_ptr<FfmpegSink>> start(const std::string& ffmpeg, const std::string& out,
                                                   RenderOutput kind, int width, int height, double fps) {
    std::unique_ptr<FfmpegSink> sink(new FfmpegSink());
    sink->out_ = out;
    sink->partial_ = out + ".partial-" + std::to_string(::getpid());
    sink->ffprobe_ = find_on_path("ffprobe");
    char log_name[] = "/tmp/doodle-ffmpeg-XXXXXX";
    int log_fd = mkstemp(log_name);
    if (log_fd < 0) return make_error(out, "cannot create a temporary file for ffmpeg's messages");
    sink->log_path_ = log_name;
    std::ostringstream rate;
    rate.precision(10);
    rate << fps;
    std::vector<std::string> argv = {ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgba",
                                     "-s", std::to_string(width) + "x" + std::to_string(height),
                                     "-framerate", rate.str(), "-i", "pipe:0"};
    if (kind == RenderOutput::mp4) {
      for (const char* arg : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p",
                              "-movflags", "+faststart", "-f", "mp4"})
        argv.push_back(arg);
    } else {
      for (const char* arg : {"-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
                              "-loop", "0", "-f", "gif"})
        argv.push_back(arg);
    }
    argv.push_back(sink->partial_);

    int fds[2];
    if (pipe(fds) != 0) {
      close(log_fd);
      return make_error(out, "cannot create a pipe to ffmpeg");
    }
    fcntl(fds[1], F_SETFD, FD_CLOEXEC);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, log_fd);
    std::vector<char*> c_argv;
    for (auto& arg : argv) c_argv.push_back(arg.data());
    c_argv.push_back(nullptr);
    int spawned = posix_spawn(&sink->pid_, ffmpeg.c_str(), &actions, nullptr, c_argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    close(log_fd);
    if (spawned != 0) {
      close(fds[1]);
      sink->pid_ = -1;
      return make_error(out, "cannot start " + ffmpeg + ": " + std::strerror(spawned));
    }
    sink->pipe_ = fds[1];
    return sink;
  }

  ~FfmpegSink() override { abandon(); }

  std::string write(std::vector<uint8_t>& rgba) override {
    ++frames_written_;
    const uint8_t* data = rgba.data();
    size_t left = rgba.size();
    while (left > 0) {
      ssize_t n = ::write(pipe_, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        close(pipe_);
        pipe_ = -1;
        wait_for_ffmpeg();
        return "ffmpeg stopped reading frames" + ffmpeg_says();
      }
      data += n;
      left -= size_t(n);
    }
    return "";
  }

  std::string finish() override {
    close(pipe_);
    pipe_ = -1;
    int status = wait_for_ffmpeg();
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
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
    std::error_code error;
    std::filesystem::rename(partial_, out_, error);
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
    if (pipe_ >= 0) close(pipe_);
    pipe_ = -1;
    wait_for_ffmpeg();
    std::error_code error;
    if (!partial_.empty()) std::filesystem::remove(partial_, error);
    if (!log_path_.empty()) std::filesystem::remove(log_path_, error);
    partial_.clear();
    log_path_.clear();
  }

 private:
  FfmpegSink() = default;
  int wait_for_ffmpeg() {
    int status = 0;
    if (pid_ > 0) {
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      last_status_ = status;
    }
    return last_status_;
  }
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
                              "stream=nb_read_packets", "-of", "csv=p=0", partial_},
                             false, [&](const std::string& line) { packets += line; });
    long counted = std::strtol(packets.c_str(), nullptr, 10);
    if (status != 0 || counted != long(frames_written_))
      return "the video is incomplete (" + std::to_string(counted) + " of " + std::to_string(frames_written_) +
             " frames readable; disk full?)";
    return "";
  }

  std::string out_, partial_, log_path_, ffprobe_;
  size_t frames_written_ = 0;
  pid_t pid_ = -1;
  int pipe_ = -1;
  int last_status_ = 0;
};

// PNG frames frame_0000.png ... into a folder; encoding (the slow part) runs on worker threads.
class PngFolderSink : public FrameSink {
 public:
  static Result<std::unique_ptr<PngFolderSink>> start(const std::string& folder, int width, int height) {
    namespace fs = std::filesystem;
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
    return sink;
  }

  ~PngFolderSink() override { stop(); }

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
      std::string path = (std::filesystem::path(staging_) / name).string();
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
    namespace fs = std::filesystem;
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
      for (size_t i = 0; i < set_aside; ++i) fs::rename(fs::path(aside) / old_frames[i], fs::path(folder_) / old_frames[i], ignored);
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
    if (!staging_.empty()) std::filesystem::remove_all(staging_, error);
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

// ---- Progress on stderr (only when it is a terminal) ---------------------------------------------

class ProgressBar {
 public:
  ProgressBar(bool enabled, int total, bool lines = false)
      : enabled_(enabled && (lines || isatty(STDERR_FILENO))), lines_(lines), total_(total) {}
  void update(int done) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    if (lines_) {  // for a program reading us (the editor's export progress bar)
      std::fprintf(stderr, "progress %d/%d\n", done, total_);
      std::fflush(stderr);
      return;
    }
    double seconds = std::chrono::duration<double>(now - start_).count();
    constexpr int kBar = 30;
    int filled = total_ > 0 ? done * kBar / total_ : kBar;
    std::fprintf(stderr, "\rrendering [%s%s] %d/%d frames, %.0f fps ", std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(kBar - filled), '.').c_str(), done, total_, seconds > 0 ? done / seconds : 0.0);
    if (done >= total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  void abort() {
    if (enabled_ && !lines_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_, lines_;
  int total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

// What every render shares: the sketch animated, an offscreen GL context of the asked size with
// its renderer, and the frames' scene with the camera planned. On the heap, since the frames
// borrow the scene.
struct RenderJob {
  std::optional<AnimatedScene> animated;
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<GlRenderer> renderer;
  std::optional<FrameSequence> frames;
};

// Loads and animates the sketch and sets up the GL side; on failure reports it (exit code in
// exit_code) and returns null.
std::unique_ptr<RenderJob> start_render(const Args& args, const std::string& sketch_path, const std::string& out_path,
                                        const RenderSettings& settings, CameraMode camera, int& exit_code) {
  auto sketch = read_sketch_or_report(args, sketch_path, exit_code);
  if (!sketch) return nullptr;
  auto job = std::make_unique<RenderJob>();
  job->animated = animate_scene_or_report(args, sketch_path, *sketch, exit_code);
  if (!job->animated) return nullptr;
  const AnimatedScene& scene = *job->animated;
  // A pose with impossible numbers (a broken plugin's program) is refused before anything is
  // drawn, as bake and export refuse it: a render of garbage is not a render.
  if (auto finite = check_frames_finite(bake(scene.animation, settings.fps)); !finite) {
    exit_code = report_error(args, sketch_path, finite.error().text());
    return nullptr;
  }

  auto context = OffscreenContext::create(settings.width, settings.height);
  if (!context) {
    exit_code = report_error(args, out_path, context.error().text());
    return nullptr;
  }
  job->context = std::move(context.value());
  auto renderer = GlRenderer::create();
  if (!renderer) {
    exit_code = report_error(args, out_path, renderer.error().text());
    return nullptr;
  }
  job->renderer = std::move(renderer.value());

  AnimatedSceneView view;
  view.skeleton = &scene.scene.skeleton;
  view.duration = scene.animation.duration();
  view.start_time = scene.animation.start_time();
  view.sample_pose = [&scene](double t, Pose& pose) { scene.animation.sample_into(t, pose); };
  view.doodle = scene.scene.motion.points;
  view.stroke_starts = scene.scene.motion.stroke_starts;
  view.tokens = scene.recognition.tokens;
  view.motions = scene.recognition.motions;
  view.jump_line_height = scene.scene.thresholds.h_walk;
  FrameSettings frame_settings;
  frame_settings.width = settings.width;
  frame_settings.height = settings.height;
  frame_settings.fps = settings.fps;
  frame_settings.camera = camera;
  frame_settings.show_skeleton = settings.show_skeleton;
  job->frames.emplace(view, frame_settings);
  return job;
}

// `--onion N -o OUT.png`: one still, seen by a camera that holds every pose, written whole or not
// at all (an earlier OUT.png stays as it was when anything fails).
int render_onion_still(const Args& args, const std::string& sketch_path, const std::string& out_path,
                       const RenderSettings& settings) {
  std::string extension = std::filesystem::path(out_path).extension().string();
  for (auto& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png")
    return report_usage("render", "--onion draws one still: -o must name a .png file, not '" + out_path + "'");
  int exit_code = kExitOk;
  auto job = start_render(args, sketch_path, out_path, settings, CameraMode::fit, exit_code);
  if (!job) return exit_code;
  DrawList list;
  job->frames->build_onion(settings.onion_ghosts, list);
  job->context->bind_framebuffer();
  job->renderer->draw(list, job->frames->camera(job->frames->count() - 1),
                      job->context->full_view(job->frames->settings().pixel_ratio()));
  std::vector<uint8_t> rgba;
  job->context->read_rgba(rgba);
  std::string png;
  if (!encode_png(rgba, settings.width, settings.height, png)) return report_error(args, out_path, "cannot encode the PNG");
  if (auto written = write_file_atomically(out_path, png); !written) return report_error(args, "", written.error().text());
  return kExitOk;
}

// --onion N: whole numbers from 1 to kMaxOnionGhosts; more ghosts stop reading as poses and
// become a smear (and a typo of 1000 would spend minutes on it).
constexpr int kMaxOnionGhosts = 64;
std::optional<int> onion_option(const Args& args, int& exit_code) {
  std::string text = args.get("--onion");
  char* end = nullptr;
  long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 1 || value > kMaxOnionGhosts) {
    exit_code = report_usage("render", "--onion must be a whole number of ghost poses from 1 to " +
                                           std::to_string(kMaxOnionGhosts) + ", not '" + text + "'");
    return std::nullopt;
  }
  return int(value);
}

int run(const Args& args) {
  int exit_code = kExitOk;
  auto file = single_file_argument("render", args, exit_code);
  if (!file) return exit_code;
  if (!args.has("-o") || args.get("-o").empty())
    return report_usage("render", "missing -o OUT (an .mp4, a .gif or a folder for PNG frames)");
  auto fps = positive_option("render", args, "--fps", 30, exit_code);
  if (!fps) return exit_code;
  RenderSettings settings;
  settings.fps = *fps;
  if (args.has("--size") && !parse_size(args.get("--size"), settings.width, settings.height))
    return report_usage("render", "--size must be WxH from 16x16 to 8192x8192, not '" + args.get("--size") + "'");
  if (args.has("--camera")) {
    auto camera = parse_camera_mode(args.get("--camera"));
    if (!camera) return report_usage("render", camera.error().text());
    settings.camera = *camera;
  }
  settings.show_skeleton = args.has("--skeleton");
  settings.progress_lines = args.has("--progress-lines");
  if (args.has("--onion")) {
    auto ghosts = onion_option(args, exit_code);
    if (!ghosts) return exit_code;
    if (settings.camera == CameraMode::follow)
      return report_usage("render", "--onion draws one still of the whole motion: it cannot --camera follow");
    settings.onion_ghosts = *ghosts;
  }
  return render_sketch_file(args, *file, args.get("-o"), settings);
}

DOODLE_COMMAND(Command{"render", "render FILE -o OUT [--fps N] [--size WxH] [--camera auto|fit|follow] [--skeleton] [--progress-lines] [--onion N]",
                       "renders the animation headless: .mp4, .gif or a folder of PNG frames; with --onion N, OUT.png is one still with N ghost poses",
                       {"-o", "--fps", "--size", "--camera", "--onion"}, &run, {"--skeleton", "--progress-lines"}});

}  // namespace

Result<RenderOutput> render_output_kind(const std::string& out_path) {
  std::string extension = std::filesystem::path(out_path).extension().string();
  for (auto& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  std::error_code error;
  if (extension == ".mp4") return RenderOutput::mp4;
  if (extension == ".gif") return RenderOutput::gif;
  if (extension.empty() || out_path.back() == '/' || std::filesystem::is_directory(out_path, error))
    return RenderOutput::png_folder;
  if (extension == ".png")  // a still, not an animation
    return make_error(out_path, "an animation cannot go into one .png: name an .mp4, a .gif or a folder for PNG "
                                "frames, or add --onion N for one still with N ghost poses");
  return make_error(out_path, "cannot render to '" + extension + "' files: name an .mp4, a .gif or a folder for PNG frames");
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    std::string candidate = dir + "/" + name;
    struct stat info;
    if (stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

int render_sketch_file(const Args& args, const std::string& sketch_path, const std::string& out_path,
                       const RenderSettings& settings) {
  if (settings.onion_ghosts > 0) return render_onion_still(args, sketch_path, out_path, settings);
  auto kind = render_output_kind(out_path);
  if (!kind) return report_usage("render", kind.error().text());
  if (*kind == RenderOutput::mp4 && (settings.width % 2 || settings.height % 2))
    return report_usage("render", "an .mp4 needs an even width and height, not " + std::to_string(settings.width) +
                                      "x" + std::to_string(settings.height));
  std::string ffmpeg;
  if (*kind != RenderOutput::png_folder) {
    ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty())
      return report_error(args, out_path,
                          "ffmpeg is not on PATH; install it (apt-get install ffmpeg) or render PNG frames into a folder");
  }

  int exit_code = kExitOk;
  auto job = start_render(args, sketch_path, out_path, settings, settings.camera, exit_code);
  if (!job) return exit_code;
  FrameSequence& frames = *job->frames;
  const FrameSettings& frame_settings = frames.settings();
  OffscreenContext& context = *job->context;
  GlRenderer& renderer = *job->renderer;

  std::unique_ptr<FrameSink> sink;
  if (*kind == RenderOutput::png_folder) {
    auto png = PngFolderSink::start(out_path, settings.width, settings.height);
    if (!png) return report_error(args, "", png.error().text());
    sink = std::move(png.value());
  } else {
    auto video = FfmpegSink::start(ffmpeg, out_path, *kind, settings.width, settings.height, settings.fps);
    if (!video) return report_error(args, "", video.error().text());
    sink = std::move(video.value());
  }

  // A dead ffmpeg must show up as a failed write, not kill us; an interrupt stops the loop so
  // that no partial output or ffmpeg log is left behind.
  auto previous_sigpipe = std::signal(SIGPIPE, SIG_IGN);
  auto previous_sigint = std::signal(SIGINT, on_interrupt);
  auto previous_sigterm = std::signal(SIGTERM, on_interrupt);
  auto previous_sighup = std::signal(SIGHUP, on_interrupt);
  ProgressBar progress(settings.progress, frames.count(), settings.progress_lines);
  DrawList list;
  std::vector<uint8_t> rgba;
  std::string failure;
  const View gl_view = context.full_view(frame_settings.pixel_ratio());
  for (int i = 0; i < frames.count() && failure.empty(); ++i) {
    frames.build(i, list);
    context.bind_framebuffer();
    renderer.draw(list, frames.camera(i), gl_view);
    context.read_rgba(rgba);
    failure = g_interrupted ? "interrupted" : sink->write(rgba);
    progress.update(i + 1);
  }
  if (failure.empty()) failure = g_interrupted ? "interrupted" : sink->finish();
  if (!failure.empty()) sink->abandon();
  std::signal(SIGPIPE, previous_sigpipe);
  std::signal(SIGINT, previous_sigint);
  std::signal(SIGTERM, previous_sigterm);
  std::signal(SIGHUP, previous_sighup);
  if (!failure.empty()) {
    progress.abort();
    return report_error(args, out_path, failure);
  }
  return kExitOk;
}

}  // namespace doodle::cli
