/* The motion plugin ABI: plain C, one exported entry point, versioned before anything else.
 * A plugin is a shared module exporting `doodle_plugin_entry()`; see plugins/example/ and the
 * "The ABI" section of docs/plugins.md. */
#ifndef DOODLE_PLUGIN_H
#define DOODLE_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The ABI is MAJOR.MINOR. A plugin built for M.m loads in a host of M.n for every n >= m: a minor
 * only adds (a field at the end of a struct, an extension, an optional callback), and a host
 * keeps what every older minor of its major had. Another major, or a newer minor than the host's,
 * is refused before init runs, with the module and both versions. The major changes when a struct
 * changes in a way a plugin built before would misread.
 *
 * 2.0: struct_size first in every struct that may grow (doodle_gesture, doodle_identification,
 *      doodle_thresholds, doodle_motion_desc, doodle_host, doodle_host_log), the minor and an
 *      optional deinit in the descriptor, get_extension with "doodle.log". Major 1 had no sizes:
 *      fields were appended to doodle_gesture and doodle_identification within it without a
 *      marker, so a newer plugin in an older host read past the end of what that host filled.
 *      Plugins of major 1 are refused; they build against this header unchanged (see
 *      DOODLE_PLUGIN_ABI_VERSION) and then declare 2.0. */
#define DOODLE_PLUGIN_ABI_MAJOR 2u
#define DOODLE_PLUGIN_ABI_MINOR 0u
/* The major, under the name major 1 gave the one version number: a descriptor whose first field
 * is DOODLE_PLUGIN_ABI_VERSION and that says nothing of a minor declares MAJOR.0. */
#define DOODLE_PLUGIN_ABI_VERSION DOODLE_PLUGIN_ABI_MAJOR

/* The compatibility rule, as the host applies it (after CLAP's clap_version_is_compatible). */
static inline int doodle_plugin_abi_is_compatible(uint32_t host_major, uint32_t host_minor,
                                                  uint32_t plugin_major, uint32_t plugin_minor) {
  return plugin_major == host_major && plugin_minor <= host_minor;
}

/* Whether a struct that starts with struct_size holds `field`. The fields below without a "since"
 * mark are there in every host and plugin of this major; a field marked "since 2.N" may be read
 * (or, in what the host hands out to be filled, written) only where this is true, because a host
 * or plugin built before that minor never wrote it and its struct ends before it. */
#define DOODLE_HAS_FIELD(ptr, type, field)          \
  ((ptr) != NULL && (size_t)(ptr)->struct_size >= \
                        offsetof(type, field) + sizeof(((const type*)0)->field))

#if defined(__GNUC__)
#define DOODLE_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define DOODLE_PLUGIN_EXPORT
#endif

/* What the host measured on one word of the doodle (the tokens between two ground contacts or
 * pauses). Lengths in metres, times in seconds, y up, ground y = 0. */
typedef struct doodle_gesture {
  uint32_t struct_size;      /* sizeof(doodle_gesture) in the host that measured it */
  const char* word;          /* its tokens, e.g. "ab", "abab", "ef", "h"; a backward word mirrored (e and f swapped) */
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
  double clockwise_measure;  /* clockwise_loops before rounding (from the total turning): its
                                distance from the nearest half says how clear the loops' sense was */
  /* The path's structure (scribbles are told from gestures by it), on the path resampled evenly: */
  int sharp_corners;         /* places where it turns by sharp_turn_deg or more within sharp_turn_reach */
  int turning_runs;          /* stretches turning one way by turning_run_deg or more before turning the
                                other way: an arc 1, a front flip 1, a back flip or an "m" 3, a zigzag
                                one per corner */
  double turning;            /* total turning, either way, in turns (an arc about 0.5, a loop 1 more) */
  /* Fields of later minors go here, each marked "since 2.N" (read them with DOODLE_HAS_FIELD). */
} doodle_gesture;

/* Thresholds of recognition by name ("h_walk", "d_maxstep", "tiptoe_alpha", ...; `doodle vocab show`
 * lists them), already scaled for the character. The host's table holds every default, so a plugin
 * keeps none of its own: pass DOODLE_NO_FALLBACK. A name the host does not have (a misspelling)
 * gives the fallback, NaN, which fails every comparison, and the plugin's trial run at load warns
 * about it in the vocabulary's messages. */
#if defined(__GNUC__)
#define DOODLE_NO_FALLBACK (__builtin_nan(""))
#else
#include <math.h>
#define DOODLE_NO_FALLBACK ((double)NAN)
#endif
typedef struct doodle_thresholds {
  uint32_t struct_size;      /* sizeof(doodle_thresholds) in the host */
  const void* context;
  double (*get)(const void* context, const char* name, double fallback);
} doodle_thresholds;

/* What an identification decided. The host pre-fills it from the gesture; a plugin corrects it. */
typedef struct doodle_identification {
  uint32_t struct_size;      /* sizeof(doodle_identification) in the host; a plugin never changes it */
  double height;             /* the apex height the motion should reach */
  int rotations;             /* flips */
  int twists;                /* twisting moves */
  int in_place;              /* 1 for motions that travel nowhere (stand, stomp_in_place): no direction */
  const char* refusal;       /* when refusing: why, in a few words of static storage ("its loops turn
                                sharply"); shown in an unknown's reason. The host sets it to NULL. */
} doodle_identification;

/* Returns 1 when the gesture is this motion (filling `out`), 0 when it is not. */
typedef int (*doodle_identify_fn)(void* user, const doodle_gesture* gesture,
                                  const doodle_thresholds* thresholds, doodle_identification* out);

typedef struct doodle_motion_desc {
  uint32_t struct_size;      /* sizeof(doodle_motion_desc) in the plugin, so the struct can grow */
  const char* name;          /* motion type, e.g. "walk"; unique in a vocabulary */
  const char* expression;    /* token regular expression over a b e f g h, e.g. "a(ba)+b" */
  const char* program;       /* staged keyframe program in the vocabulary data, e.g. "walk" */
  int has_backward;          /* 1 when it has a backwards-travelling variant */
  int priority;              /* higher is asked first when several expressions match */
  doodle_identify_fn identify;
  void* user;
  const char* summary;       /* one line: how it is drawn */
} doodle_motion_desc;

/* What the host offers a plugin. It stays valid from init until the plugin's deinit returns, so a
 * plugin may keep the pointer. register_motion works only while init runs; log and get_extension
 * work at any time, from any thread. */
typedef struct doodle_host doodle_host;
struct doodle_host {
  uint32_t struct_size;      /* sizeof(doodle_host) in the host */
  uint32_t abi_version;      /* the host's DOODLE_PLUGIN_ABI_MAJOR */
  uint32_t abi_minor;        /* the host's DOODLE_PLUGIN_ABI_MINOR */
  void* host_data;
  /* Registers a motion; returns 0, or nonzero when refused (the host lists why). */
  int (*register_motion)(void* host_data, const doodle_motion_desc* motion);
  /* An informational message (a line; no need for a newline): the command line prints it on
   * stderr as "doodle: plugin NAME: message", the editor shows it in its log panel. */
  void (*log)(void* host_data, const char* message);
  /* The capability named `id` ("doodle.log", see below), or NULL when this host has none of that
   * name: capabilities are added by id, with no change to this struct. */
  const void* (*get_extension)(const doodle_host* host, const char* id);
};

/* Extension "doodle.log": messages with a severity (warnings and errors stand out in the log). */
#define DOODLE_EXTENSION_LOG "doodle.log"
#define DOODLE_LOG_INFO 0u
#define DOODLE_LOG_WARNING 1u
#define DOODLE_LOG_ERROR 2u
typedef struct doodle_host_log {
  uint32_t struct_size;      /* sizeof(doodle_host_log) in the host */
  void (*log)(const doodle_host* host, uint32_t severity, const char* message);
} doodle_host_log;

typedef struct doodle_plugin_descriptor {
  uint32_t abi_version;      /* DOODLE_PLUGIN_ABI_MAJOR the plugin was built for. First, and first for
                                good: every host reads it here before anything else, so a plugin of
                                another major is refused by name instead of misread. */
  const char* name;          /* e.g. "locomotion" */
  const char* version;
  const char* description;
  /* Registers the plugin's motions. Fast; returns 0, or nonzero to refuse loading (a plugin that
   * refuses gets no deinit: it undoes what it did before it returns). */
  int (*init)(const doodle_host* host);
  /* After major 1's fields, so a descriptor written {DOODLE_PLUGIN_ABI_VERSION, name, version,
   * description, init} still builds (it declares MAJOR.0, without deinit): */
  uint32_t abi_minor;        /* DOODLE_PLUGIN_ABI_MINOR of the header it was built with */
  /* Optional (NULL for none): called once for each init that returned 0, with the same host, when
   * the vocabulary that loaded the plugin is unloaded (the last copy of it, and of its motions, is
   * gone), so after every identify call. Frees what init allocated. */
  void (*deinit)(const doodle_host* host);
  /* Fields of later minors go here; the host reads one only from a plugin whose abi_minor has it. */
} doodle_plugin_descriptor;

/* A descriptor for this header's version:
 *   static const doodle_plugin_descriptor entry =
 *       DOODLE_PLUGIN_DESCRIPTOR("mymoves", "1.0", "what it adds", init, NULL); */
#define DOODLE_PLUGIN_DESCRIPTOR(name, version, description, init, deinit) \
  { DOODLE_PLUGIN_ABI_MAJOR, (name), (version), (description), (init), DOODLE_PLUGIN_ABI_MINOR, (deinit) }

/* The one exported symbol. */
typedef const doodle_plugin_descriptor* (*doodle_plugin_entry_fn)(void);
#define DOODLE_PLUGIN_ENTRY_SYMBOL "doodle_plugin_entry"

#ifdef __cplusplus
}
#endif

#endif /* DOODLE_PLUGIN_H */
