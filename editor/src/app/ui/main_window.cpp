// The main window's GLFW callbacks: pointer events queued for the canvas with their own time
// stamps, and ImGui's input queued too and fed one transition per button and key per frame
// (UiInputQueue), so that a tap within one frame is not lost. ImGui's backend installs none.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <cfloat>
#include <imgui.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

namespace {

EditorHost& app_of(GLFWwindow* window) { return *static_cast<EditorHost*>(glfwGetWindowUserPointer(window)); }

void on_cursor(GLFWwindow* window, double x, double y) {
  EditorHost& app = app_of(window);
  app.cursor_x = x, app.cursor_y = y;
  app.ui.events.push_back({PointerEvent::move, 0, x, y, 0, glfwGetTime()});
  app.imgui_input.push(UiInput::cursor_at(x, y), glfwGetTime());
  app.wake_frames = 3;
}

void on_button(GLFWwindow* window, int button, int action, int) {
  EditorHost& app = app_of(window);
  app.ui.events.push_back({action == GLFW_PRESS ? PointerEvent::press : PointerEvent::release, button, app.cursor_x,
                           app.cursor_y, 0, glfwGetTime()});
  app.imgui_input.push(UiInput::button_event(button, action == GLFW_PRESS), glfwGetTime());
  app.wake_frames = 3;
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
  EditorHost& app = app_of(window);
  app.ui.events.push_back({PointerEvent::scroll, 0, app.cursor_x, app.cursor_y, dy, glfwGetTime()});
  app.imgui_input.push(UiInput::scroll_by(dx, dy), glfwGetTime());
  app.wake_frames = 3;
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  EditorHost& app = app_of(window);
  // A repeat is a press for the shortcuts only: ImGui repeats held keys itself.
  if (action == GLFW_REPEAT)
    app.imgui_input.push(UiInput::key_repeat(key, mods), glfwGetTime());
  else
    app.imgui_input.push(UiInput::key_event(key, action == GLFW_PRESS, mods), glfwGetTime());
  app.wake_frames = 3;
}

void on_char(GLFWwindow* window, unsigned character) {
  EditorHost& app = app_of(window);
  app.imgui_input.push(UiInput::text_input(character), glfwGetTime());
  app.wake_frames = 3;
}
void on_refresh(GLFWwindow* window) { app_of(window).wake_frames = 3; }
void on_size(GLFWwindow* window, int, int) { app_of(window).wake_frames = 3; }
void on_focus(GLFWwindow* window, int focused) {
  if (ImGui::GetCurrentContext()) ImGui::GetIO().AddFocusEvent(focused != 0);
  app_of(window).wake_frames = 3;
}

void on_close(GLFWwindow* window) {
  EditorHost& app = app_of(window);
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  request_quit(app);
  app.wake_frames = 3;
}

}  // namespace

void install_window_callbacks(EditorHost& app) {
  GLFWwindow* window = app.window;
  glfwSetWindowUserPointer(window, &app);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
  glfwSetCharCallback(window, on_char);
  glfwSetWindowRefreshCallback(window, on_refresh);
  glfwSetFramebufferSizeCallback(window, on_size);
  glfwSetWindowFocusCallback(window, on_focus);
  glfwSetWindowCloseCallback(window, on_close);
  glfwGetCursorPos(window, &app.cursor_x, &app.cursor_y);
}

// One frame's share of the queued input into ImGuiIO, after ImGui_ImplGlfw_NewFrame (which sets the
// display size and the time, and would read the mouse as it is now, not as it was at the events).
void feed_imgui_input(EditorHost& app, ImGuiIO& io) {
  UiInputState& state = app.imgui_state;
  std::vector<UiInput> frame = app.imgui_input.take_frame();
  state.apply(frame);
  // ImGui times double clicks (and key repeat) by its own clock: it reads when the frame's events
  // arrived, so that frames spent catching up on a slow machine do not count (ui_clock).
  double clock = ui_clock(app.imgui_clock, frame, state, glfwGetTime());
  if (app.imgui_clock > 0) io.DeltaTime = float(clock - app.imgui_clock);
  app.imgui_clock = clock;
  io.MousePos = state.has_cursor ? ImVec2(float(state.x), float(state.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int i = 0; i < UiInputState::kButtons && i < IM_ARRAYSIZE(io.MouseDown); ++i)
    io.MouseDown[i] = state.buttons[size_t(i)];
  io.MouseWheel += float(state.wheel_y);
  io.MouseWheelH += float(state.wheel_x);
  for (int k = 0; k < UiInputState::kKeys && k < IM_ARRAYSIZE(io.KeysDown); ++k) io.KeysDown[k] = state.keys[size_t(k)];
  auto down = [&](int a, int b) { return state.keys[size_t(a)] || state.keys[size_t(b)]; };
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
  for (unsigned character : state.text) io.AddInputCharacter(character);
}

}  // namespace doodle::editor
