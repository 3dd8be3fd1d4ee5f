// The editor's main loop: GLFW + OpenGL 3.3 + Dear ImGui 1.86. Opens the window, lays out the
// canvas and the panels each frame, autosaves, offers to recover a crashed session, sleeps in
// glfwWaitEventsTimeout when nothing moves, and shuts everything down on every way out. What each
// frame draws lives in files of its own (editor_host.hpp lists them).
//
// [SECTION] Start: the ImGui context, the document, recovery
// [SECTION] Frames
// [SECTION] run_editor: the window's life, with one way out
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <time.h>

#include <doodle/files.hpp>
#include <doodle/gl_renderer.hpp>

#include "app/ui/editor_app.hpp"
#include "app/ui/editor_host.hpp"
#include "app/ui/ui_layer_cache.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// [SECTION] Start
// ---------------------------------------------------------------------------------------------

// ImGui's context and its GLFW and OpenGL backends for the window, shut down in reverse when it goes.
class ImGuiSession {
 public:
  explicit ImGuiSession(EditorHost& app) {
    GLFWwindow* window = app.window;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember
    // Events are stamped when the loop polls them, so on a slow machine two clicks 0.1 s apart can
    // read a frame further apart: the desktops' own double-click time (0.4-0.5 s), not ImGui's 0.3.
    io.MouseDoubleClickTime = 0.5f;
    ImGui::StyleColorsLight();
    ImGui::GetStyle().FrameRounding = 3;
    ImGui::GetStyle().WindowRounding = 0;
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    std::error_code font_error;
    if (fs::exists(font, font_error)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    {
      // The keys whose state ImGui reads: its key map (set by the backend) and the modifiers.
      std::vector<int> state_keys(std::begin(io.KeyMap), std::end(io.KeyMap));
      for (int key : {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT,
                      GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT, GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER})
        state_keys.push_back(key);
      app.imgui_input.set_state_keys(state_keys);
    }
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// The exports, autosave, recent files and the stats file; then the document the options name,
// the input they replay and the crashed session to offer.
void start_session(EditorHost& app, const EditorOptions& options) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  ui.exports = std::make_unique<ExportJobs>([] { glfwPostEmptyEvent(); });  // wakes the idle loop
  ui.autosaver = std::make_unique<Autosaver>(default_session_files());
  ui.recent_list_file = ui.autosaver->files().recent_files();
  ui.recent_files = read_recent_files(ui.recent_list_file);
  // The editor's settings; the first run opens the getting-started guide.
  ui.settings_file = default_editor_settings_file();
  std::string settings_problem;
  ui.settings = read_editor_settings(ui.settings_file, &settings_problem);
  if (!settings_problem.empty()) document.log.error(settings_problem);
  ui.show_guide = !ui.settings.guide_seen;
  if (const char* stats = std::getenv("DOODLE_EDITOR_STATS")) app.stats_path = stats;
  document.log.info("doodle editor: " + std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))));
  if (!options.file.empty()) {
    std::error_code error;
    if (fs::exists(options.file, error))
      open_file(ui, options.file);
    else {
      // A new file of that name: saved there on the first Ctrl+S.
      document.set_path(options.file);
      document.log.info("new sketch " + options.file + " (written on the first save)");
    }
  } else {
    document.log.info(document.scene().character.status);
  }
  if (!options.replay_input.empty()) {
    std::ifstream in(options.replay_input, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    auto events =
        in ? parse_input_log(text.str()) : Result<std::vector<InputEvent>>(make_error("", "cannot open file"));
    if (events) {
      replay_input(document, *events);
      document.log.info("replayed " + std::to_string(events->size()) + " input events from " + options.replay_input);
    } else {
      document.log.error(options.replay_input + ": " + events.error().text());
    }
  }
  std::vector<std::string> set_aside;
  ui.recovery = find_recovery(ui.autosaver->files(), &set_aside);
  for (const auto& bad : set_aside)
    document.log.error("an autosave could not be read; it is kept as " + bad + " and not offered");
  if (ui.recovery) ui.request_recovery = true;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Frames
// ---------------------------------------------------------------------------------------------

// Draws frames until the user quits.
void run_frames(EditorHost& app, GlRenderer& renderer) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  GLFWwindow* window = app.window;
  ImGuiIO& io = ImGui::GetIO();
  DrawList scene;
  auto layer_cache = std::make_unique<UiLayerCache>();  // GL objects: goes before the context
  std::string title;
  double next_frame = 0, last_frame = glfwGetTime();
  while (!ui.quit) {
    // Queued input for ImGui keeps frames coming until it is all fed.
    bool busy = document.animating() || app.wake_frames > 0 || ui.drawing || !app.imgui_input.empty();
    if (busy) {
      double wait = next_frame - glfwGetTime();
      if (wait > 0)
        glfwWaitEventsTimeout(wait);
      else
        glfwPollEvents();
      if (glfwGetTime() < next_frame) continue;  // an event came early: it is queued with its time
    } else {
      glfwWaitEventsTimeout(1.0);
      ++ui.stats.idle_waits;
      // A running export's elapsed time is redrawn once a second; a finished one is logged.
      if (ui.exports->status().running > 0 || ui.exports->has_outcomes())
        app.wake_frames = std::max(app.wake_frames, 1);
      ui.autosaver->update(document, glfwGetTime());
      if (app.wake_frames == 0 && !document.animating()) continue;
    }
    const double frame_start = glfwGetTime(), frame_cpu_start = process_cpu_seconds();
    next_frame = frame_start + 1.0 / 60.0;
    const double dt = std::min(0.1, frame_start - last_frame);
    last_frame = frame_start;
    const bool animating = document.animating() || ui.drawing;
    // Phase times of this frame (PerformanceStats::phase_ms): each lap ends the phase named.
    FramePhaseMs phases{}, phases_cpu{}, phases_queue{};
    double lap_start = frame_start, lap_cpu_start = cpu_seconds(CLOCK_THREAD_CPUTIME_ID),
           lap_queue_start = runqueue_seconds();
    auto lap = [&](FramePhase phase) {
      double now = glfwGetTime(), cpu = cpu_seconds(CLOCK_THREAD_CPUTIME_ID), queue = runqueue_seconds();
      phases[size_t(phase)] += float((now - lap_start) * 1000);
      phases_cpu[size_t(phase)] += float((cpu - lap_cpu_start) * 1000);
      phases_queue[size_t(phase)] += float((queue - lap_queue_start) * 1000);
      lap_start = now, lap_cpu_start = cpu, lap_queue_start = queue;
    };

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    lap(FramePhase::backend);
    feed_imgui_input(app, io);
    ImGui::NewFrame();
    ui.widgets.clear();
    float width = io.DisplaySize.x, height = io.DisplaySize.y;
    float menu_h = ImGui::GetFrameHeight(), tool_h = ImGui::GetFrameHeightWithSpacing() * float(app.toolbar_rows) + 12;
    float right_w = std::min(400.0f, width * 0.34f), timeline_h = std::min(150.0f, height * 0.25f);
    Rect toolbar{0, menu_h, width, tool_h};
    Rect right{width - right_w, menu_h + tool_h, right_w, height - menu_h - tool_h};
    Rect timeline{0, height - timeline_h, width - right_w, timeline_h};
    ui.canvas = Rect{0, menu_h + tool_h, width - right_w, std::max(10.0f, height - menu_h - tool_h - timeline_h)};
    if (!app.camera_placed || ui.fit_pending) {
      fit_to_view(ui);
      app.camera_placed = true;
      ui.fit_pending = false;
    } else if (ui.canvas.w != app.canvas_w || ui.canvas.h != app.canvas_h) {
      ui.camera = resized_view(ui.camera, app.canvas_w, app.canvas_h, ui.canvas.w, ui.canvas.h);
    }
    app.canvas_w = ui.canvas.w, app.canvas_h = ui.canvas.h;

    handle_shortcuts(app);
    const bool was_drawing = ui.drawing;
    process_canvas_input(ui);
    const bool drawing_frame = was_drawing || ui.drawing;
    lap(FramePhase::input);
    document.tick(dt, frame_start);
    follow(ui);
    ui.autosaver->update(document, frame_start);
    for (const ExportOutcome& outcome : ui.exports->take_outcomes()) {
      document.log.add(outcome.ok || outcome.cancelled ? LogLevel::info : LogLevel::error, outcome.message);
      app.last_export = outcome.message;
      if (!outcome.ok && !outcome.cancelled) ui.export_error = outcome.message;
    }
    lap(FramePhase::tick);

    draw_menu_bar(app);
    draw_toolbar(app, toolbar);
    draw_right_column(app, right);
    draw_timeline_panel(ui, timeline);
    draw_gesture_sheet(ui);
    draw_canvas_message(ui);
    draw_help_windows(app);
    if (ui.show_demo) ImGui::ShowDemoWindow(&ui.show_demo);
    draw_prompts(app);
    app.popup_enter = app.popup_escape = false;
    draw_canvas_overlay(ui);
    ImGui::Render();
    lap(FramePhase::panels);

    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, fb_w, fb_h);
    const float clear_color[4] = {0.93f, 0.93f, 0.93f, 1};
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    float scale_x = width > 0 ? fb_w / width : 1, scale_y = height > 0 ? fb_h / height : 1;
    build_canvas_scene(ui, scene);
    lap(FramePhase::scene);
    View view;
    view.x = int(ui.canvas.x * scale_x);
    view.width = int(ui.canvas.w * scale_x);
    view.height = int(ui.canvas.h * scale_y);
    view.y = fb_h - int((ui.canvas.y + ui.canvas.h) * scale_y);
    view.pixel_ratio = scale_y;
    renderer.draw(scene, ui.camera, view);
    // The menu bar, the toolbar and the panels are copied from the last frame while unchanged.
    const std::vector<StillWindow> still = {
        {"##MainMenuBar", {0, 0}, {width, menu_h}},
        {"##toolbar", {toolbar.x, toolbar.y}, {toolbar.x + toolbar.w, toolbar.y + toolbar.h}},
        {"##panels", {right.x, right.y}, {right.x + right.w, right.y + right.h}}};
    layer_cache->render(ImGui::GetDrawData(), still, clear_color,
                        ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));
    app.still_redraws = layer_cache->rerenders();
    ++app.still_frames;
    lap(FramePhase::render);
    glfwSwapBuffers(window);
    lap(FramePhase::swap);

    const double frame_end = glfwGetTime();
    ++ui.stats.frames;
    if (animating) {
      ui.stats.frame_ms.push_back(float((frame_end - frame_start) * 1000));
      ui.stats.phase_ms.push_back(phases);
      ui.stats.phase_cpu_ms.push_back(phases_cpu);
      ui.stats.phase_queue_ms.push_back(phases_queue);
      ui.stats.frame_drawing.push_back(drawing_frame);
      ui.stats.frame_cpu_ms.push_back(float((process_cpu_seconds() - frame_cpu_start) * 1000));
    }
    for (double t : ui.pending_latency_events) ui.stats.latency_ms.push_back(float((frame_end - t) * 1000));
    ui.pending_latency_events.clear();
    if (app.wake_frames > 0) --app.wake_frames;
    if (document.title() != title) {
      title = document.title();
      glfwSetWindowTitle(window, title.c_str());
    }
    if (frame_end - app.last_stats_write > 1.0) {
      write_stats(app);
      app.last_stats_write = glfwGetTime();
      ui.stats.stats_write_ms = std::max(ui.stats.stats_write_ms, float((app.last_stats_write - frame_end) * 1000));
    }
  }
}

// What must reach the disk before the window goes: the last figures, the input log, the exports
// the user started, and the autosave's note that this session ended cleanly.
void finish_session(EditorHost& app, const EditorOptions& options) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  write_stats(app);
  app.stats_writer.reset();  // the last figures are on disk before the exit
  if (!options.record_input.empty()) {
    if (auto written = write_file_atomically(options.record_input, write_input_log(document.input_events())); !written)
      std::cerr << "doodle: error: " << written.error().text() << "\n";
  }
  ui.exports->wait();  // an export the user started is finished, not lost
  ui.autosaver->clean_exit();
  ui.autosaver.reset();
}

// The editor in an open window with a current context; its exit status.
int run_in_window(EditorHost& app, const EditorOptions& options) {
  ImGuiSession imgui(app);
  auto renderer = GlRenderer::create();
  if (!renderer) {
    std::cerr << "doodle: error: " << renderer.error().text() << "\n";
    return 1;
  }
  start_session(app, options);
  run_frames(app, *renderer.value());
  finish_session(app, options);
  return 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] run_editor
// ---------------------------------------------------------------------------------------------

int run_editor(const EditorOptions& options) {
  // GLFW says why a display or a context was refused; without this the user sees only "cannot".
  glfwSetErrorCallback([](int code, const char* description) {
    std::cerr << "doodle: glfw error " << code << ": " << (description ? description : "") << "\n";
  });
  if (!glfwInit()) {
    std::cerr << "doodle: error: cannot open a window (no display? DISPLAY="
              << (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "")
              << "). Without a display use: doodle render FILE -o OUT.mp4\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  int status = 1;
  {
    auto app = std::make_unique<EditorHost>();
    app->window = glfwCreateWindow(1280, 720, "doodle", nullptr, nullptr);
    if (!app->window) {
      std::cerr << "doodle: error: cannot create an OpenGL 3.3 window\n";
    } else {
      glfwMakeContextCurrent(app->window);
      glfwSwapInterval(1);
      // Ours only: ImGui's backend is initialised without callbacks and gets its input from our queue.
      install_window_callbacks(*app);
      status = run_in_window(*app, options);
      GLFWwindow* window = app->window;
      app.reset();  // the session (document, plugins, exports) goes while the window still exists
      glfwDestroyWindow(window);
    }
  }
  glfwTerminate();
  return status;
}

}  // namespace doodle::editor
