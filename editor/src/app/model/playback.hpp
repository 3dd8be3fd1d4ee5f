// The play clock: animation time, play/pause, speed, loop. Time 0 is the first motion's start.
#pragma once

namespace doodle::editor {

struct Playback {
  double time = 0;  // seconds into the animation
  bool playing = false;
  bool loop = false;
  double speed = 1.0;  // 0.1 .. 4

  void play(double duration) {
    if (time >= duration) time = 0;
    playing = true;
  }
  void pause() { playing = false; }
  // The [ and ] keys: the next speed step down or up (0.1x .. 4x); a speed between steps (the
  // timeline's slider) goes to the nearest step that way.
  void slower() {
    for (int i = kSpeedSteps - 1; i >= 0; --i) {
      if (kSpeeds[i] < speed - 1e-6) {
        speed = kSpeeds[i];
        return;
      }
    }
  }
  void faster() {
    for (int i = 0; i < kSpeedSteps; ++i) {
      if (kSpeeds[i] > speed + 1e-6) {
        speed = kSpeeds[i];
        return;
      }
    }
  }
  static constexpr int kSpeedSteps = 9;
  static constexpr double kSpeeds[kSpeedSteps] = {0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0};
  void toggle(double duration) { playing ? pause() : play(duration); }
  void replay() { time = 0, playing = true; }
  void seek(double t, double duration) { time = t < 0 ? 0 : (t > duration ? duration : t); }
  // Moves the clock on by dt wall seconds; stops at the end unless looping. True when it moved.
  bool advance(double dt, double duration) {
    if (!playing) return false;
    time += dt * speed;
    if (time >= duration) {
      if (loop && duration > 0) {
        while (time >= duration) time -= duration;
      } else {
        time = duration;
        playing = false;
      }
    }
    return true;
  }
};

}  // namespace doodle::editor
