/* The motion plugin ABI: plain C, one exported entry point, versioned before anything else.
 * A plugin is a shared module exporting `doodle_plugin_entry()`; see plugins/example/. */
#ifndef DOODLE_PLUGIN_H
#define DOODLE_PLUGIN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a struct below changes shape; the host refuses any other version. The structs
 * the host hands to plugins (doodle_gesture, doodle_identification) may grow at their end without a
 * bump: the host fills every field, and a plugin built before a field was added never reads it. */
#define DOODLE_PLUGIN_ABI_VERSION 1u

#if defined(__GNUC__)
#define DOODLE_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define DOODLE_PLUGIN_EXPORT
#endif

/* What the host measured on one word of the doodle (the tokens between two ground contacts or
 * pauses). Lengths in metres, times in seconds, y up, ground y = 0. */
typedef struct doodle_gesture {
  const char* word;          /* its tokens, e.g. "ab", "abab", "ef", "h" */
  double t0, t1, t_apex;     /* sketch times: start, end, highest point */
  double start_x, start_y, end_x, end_y, apex_x, apex_y;
  double height;             /* apex above the ground */
  double length;             /* |end_x - start_x| */
  double alpha;              /* apex ratio (x_apex - x_start) / (x_end - x_start), 0.5 when length ~ 0 */
  int direction;             /* +1 drawn towards +x (forward), -1 towards -x (backward) */
  int loops;                 /* closed curls that turn back in x */
  int clockwise_loops;       /* of those, how many turn clockwise (x right, y up) */
  int dips;                  /* interior minima that do not turn back (an "m" top) */
  int corners;               /* kept corners between its tokens */
  int straight_tokens;       /* tokens that are straight (e f g h) */
  int flat_top;              /* 1 when a horizontal straight token forms its top */
  double pause_after;        /* seconds the pen rested (or was lifted) after it */
  int feet_together;         /* 1 when the character stands with its feet together as it begins */
  const char* previous;      /* type of the motion before, "" at the start */
  /* Added within ABI 1 (read them only from a host at least as new as this header): */
  double clockwise_measure;  /* clockwise_loops before rounding (from the total turning): its
                                distance from the nearest half says how clear the loops' sense was */
  /* The path's structure (scribbles are told from gestures by it), on the path resampled evenly: */
  int sharp_corners;         /* places where it turns by sharp_turn_deg or more within sharp_turn_reach */
  int turning_runs;          /* stretches turning one way by turning_run_deg or more before turning the
                                other way: an arc 1, a front flip 1, a back flip or an "m" 3, a zigzag
                                one per corner */
  double turning;            /* total turning, either way, in turns (an arc about 0.5, a loop 1 more) */
} doodle_gesture;

/* Thresholds of the vocabulary by name ("h_walk", "d_maxstep", "tiptoe_alpha", ...), already
 * scaled for the character. Unknown names give the fallback. */
typedef struct doodle_thresholds {
  const void* context;
  double (*get)(const void* context, const char* name, double fallback);
} doodle_thresholds;

/* What an identification decided. The host pre-fills it from the gesture; a plugin corrects it. */
typedef struct doodle_identification {
  double height;     /* the apex height the motion should reach */
  int rotations;     /* flips */
  int twists;        /* twisting moves */
  int in_place;      /* 1 for motions that travel nowhere (stand, stomp_in_place): no direction */
  /* Added within ABI 1: */
  const char* refusal; /* when refusing: why, in a few words of static storage ("its loops turn
                          sharply"); shown in an unknown's reason. The host sets it to NULL. */
} doodle_identification;

/* Returns 1 when the gesture is this motion (filling `out`), 0 when it is not. */
typedef int (*doodle_identify_fn)(void* user, const doodle_gesture* gesture,
                                  const doodle_thresholds* thresholds, doodle_identification* out);

typedef struct doodle_motion_desc {
  uint32_t struct_size;      /* sizeof(doodle_motion_desc), so the struct can grow */
  const char* name;          /* motion type, e.g. "walk"; unique in a vocabulary */
  const char* expression;    /* token regular expression over a b e f g h, e.g. "a(ba)+b" */
  const char* program;       /* staged keyframe program in the vocabulary data, e.g. "walk" */
  int has_backward;          /* 1 when it has a backwards-travelling variant */
  int priority;              /* higher is asked first when several expressions match */
  doodle_identify_fn identify;
  void* user;
  const char* summary;       /* one line: how it is drawn */
} doodle_motion_desc;

typedef struct doodle_host {
  uint32_t abi_version;
  void* host_data;
  /* Registers a motion; returns 0, or nonzero when refused (the host logs why). */
  int (*register_motion)(void* host_data, const doodle_motion_desc* motion);
  void (*log)(void* host_data, const char* message);
} doodle_host;

typedef struct doodle_plugin_descriptor {
  uint32_t abi_version;      /* DOODLE_PLUGIN_ABI_VERSION the plugin was built with */
  const char* name;          /* e.g. "locomotion" */
  const char* version;
  const char* description;
  /* Registers the plugin's motions. Fast; returns 0, or nonzero to refuse loading. */
  int (*init)(const doodle_host* host);
} doodle_plugin_descriptor;

/* The one exported symbol. */
typedef const doodle_plugin_descriptor* (*doodle_plugin_entry_fn)(void);
#define DOODLE_PLUGIN_ENTRY_SYMBOL "doodle_plugin_entry"

#ifdef __cplusplus
}
#endif

#endif /* DOODLE_PLUGIN_H */
