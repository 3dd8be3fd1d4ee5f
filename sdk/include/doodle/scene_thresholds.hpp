// The named thresholds of sketching over a 3D scene (docs/scene.md): how a doodle drawn over the
// scene camera's view is cut into gestures, which surfaces are ground, and how the body turns.
#pragma once

namespace doodle {

// Entries of the threshold table (sdk/src/vocabulary/thresholds.cpp), names prefixed "scene_".
struct SceneThresholds {
  double valley_rise = 0.01;      // image units (half the image height): the pen must fall and rise
                                  // this much around a low point for it to be a gesture's end
  double edge_on_deg = 12;        // a gesture whose travel is within this of the view direction is
                                  // drawn towards or away from the camera: refused, not guessed
  double walkable_deg = 45;       // surfaces sloping more than this are not ground
  double turn_rate_deg = 360;     // the body turns to a new heading at this mean rate (deg/s)
  double foot_offset = 0.1;       // feet (and knees) this far left and right of the gesture's plane (m)
  double shoulder_offset = 0.18;  // shoulders, elbows and wrists this far (m)
};

}  // namespace doodle
