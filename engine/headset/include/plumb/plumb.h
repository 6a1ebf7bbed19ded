/*
 * Plumb's headset engine behind a small, stable C interface, for a device app in C++/WinRT,
 * Unity (P/Invoke) or the Android NDK. C99; no C++ type crosses it.
 *
 * Objects are opaque handles, made by plumb*New / plumbPackOpen* and given back with the
 * matching plumb*Release (NULL is accepted and ignored). Every call that can fail returns a
 * PlumbError; PLUMB_OK is 0. After a failure plumbLastErrorMessage() says what went wrong on
 * this thread, naming the file where there is one ("pack.plumbpack: truncated: ..."). The
 * engine never aborts and never writes to stdout or stderr.
 *
 * Threading: a pack is read-only once open; any number of threads may register against it at
 * once, and it must outlive every walk made with it (captures and results do not refer to it).
 * Any other handle is used by one thread at a time. Registration runs its stages on the
 * engine's worker threads (plumbSetWorkerThreads limits them). Error messages are kept per
 * thread.
 *
 * Conventions: metres; a pose is a 4 x 4 matrix of 16 doubles in row-major order (m[4 * row +
 * col]) mapping column vectors, translation in the last column. The headset's world frame is
 * the device's (WinRT: Y up); the BIM frame is the model's (Z up); a registration answers
 * T_bim_from_world. Timestamps are FILETIME (100 ns units since 1601-01-01 UTC).
 *
 * Strings the engine returns are UTF-8, owned by the handle they come from, and valid until
 * the next call on that handle or its release.
 *
 * What each call costs is in docs/DEVICE.md.
 */
#ifndef PLUMB_PLUMB_H
#define PLUMB_PLUMB_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* This header's interface version; plumbApiVersion() gives the library's. */
#define PLUMB_API_VERSION 1

/* The Long Throw depth camera's image: its ray table and every depth frame are this size. */
#define PLUMB_DEPTH_WIDTH 320
#define PLUMB_DEPTH_HEIGHT 288

typedef enum PlumbError {
  PLUMB_OK = 0,
  PLUMB_ERROR_INVALID_ARGUMENT = 1,    /* a NULL handle, a wrong size, a frame out of order */
  PLUMB_ERROR_FILE_NOT_FOUND = 2,      /* cannot be opened */
  PLUMB_ERROR_FILE_UNREADABLE = 3,     /* exists, but its content cannot be parsed */
  PLUMB_ERROR_TRUNCATED = 4,           /* ends before its declared content */
  PLUMB_ERROR_CORRUPT = 5,             /* a content hash or structural check failed */
  PLUMB_ERROR_UNSUPPORTED_VERSION = 6, /* written by a newer Plumb */
  PLUMB_ERROR_UNSUPPORTED_FORMAT = 7,
  PLUMB_ERROR_WRITE_FAILED = 8, /* the session log could not be written (a full disk) */
  PLUMB_ERROR_CANCELLED = 9,    /* the progress function asked to stop */
  PLUMB_ERROR_OUT_OF_MEMORY = 10,
  PLUMB_ERROR_INTERNAL = 11 /* a fault of the engine's own: please report it */
} PlumbError;

/* What a registration concluded. Only PLUMB_REGISTERED gives a pose to show holograms with. */
typedef enum PlumbStatus {
  PLUMB_REGISTERED = 0,
  PLUMB_AMBIGUOUS = 1, /* more than one room or pose fits nearly as well: the reason says why */
  PLUMB_FAILED = 2     /* no pose fits well enough: the reason says what to do */
} PlumbStatus;

/* The kinds of work the engine counts as it registers (the cost on a device is this). */
typedef enum PlumbWork {
  PLUMB_WORK_FUSED_PIXELS = 0,
  PLUMB_WORK_DESCRIBED_POINTS = 1,
  PLUMB_WORK_NEIGHBOUR_QUERIES = 2,
  PLUMB_WORK_FEATURE_QUERIES = 3,
  PLUMB_WORK_HYPOTHESES = 4,
  PLUMB_WORK_KINDS = 5
} PlumbWork;

typedef struct PlumbPackObject* PlumbPack;
typedef struct PlumbCaptureObject* PlumbCapture;
typedef struct PlumbResultObject* PlumbResult;
typedef struct PlumbWalkObject* PlumbWalk;
typedef struct PlumbSessionLogObject* PlumbSessionLog;

/* Called during long work; return non-zero to cancel it (the call then fails with
 * PLUMB_ERROR_CANCELLED). `stage` names what is being done, `fraction` is in [0, 1]. */
typedef int (*PlumbProgressFunction)(void* user, const char* stage, double fraction);

/* ---- The library ------------------------------------------------------------------------ */

uint32_t plumbApiVersion(void);
/* "ok", "invalid argument", "file not found", ... */
const char* plumbErrorName(PlumbError error);
/* The message of the last call that failed on this thread; "" when none has. */
const char* plumbLastErrorMessage(void);
/* At most `threads` worker threads for the calls that follow (0: one per core). */
PlumbError plumbSetWorkerThreads(int32_t threads);

/* ---- Packs: one site's rooms, as plumb prepare writes them -------------------------------- */

/* Opens and verifies the pack at `path` (UTF-8), building what registration searches. It
 * keeps each room's features in memory and reads a room's dense points from the file when
 * that room is refined: the file must stay there while the pack is open. */
PlumbError plumbPackOpen(const char* path, PlumbPack* pack);
/* The same from a pack's bytes in memory (`label` names it in errors). Everything is copied
 * and kept in memory: the bytes may be freed once this returns. */
PlumbError plumbPackOpenMemory(const void* bytes, size_t size, const char* label, PlumbPack* pack);
void plumbPackRelease(PlumbPack pack);
PlumbError plumbPackGetWorkspaceCount(PlumbPack pack, size_t* count);
/* A workspace's (room's) name, owned by the pack, valid while it is open. */
PlumbError plumbPackGetWorkspaceName(PlumbPack pack, size_t workspace, const char** name);

/* ---- Captures: what the headset saw, fused as it arrives ---------------------------------- */

/* One depth frame of the Long Throw camera. */
typedef struct PlumbDepthFrame {
  uint64_t timestamp;
  /* PLUMB_DEPTH_WIDTH x PLUMB_DEPTH_HEIGHT radial millimetres, row-major; 0 is no return. */
  const uint16_t* depth_mm;
  double rig_to_world[16]; /* the rig's pose in the world frame at the frame */
} PlumbDepthFrame;

/* The camera's calibration: `rays` are PLUMB_DEPTH_WIDTH x PLUMB_DEPTH_HEIGHT unit rays x, y, z
 * in the camera frame (+x right, +y down, +z forward), row-major (the StreamRecorder's
 * Depth Long Throw_lut.bin); `rig_to_camera` the extrinsics. Copied. */
typedef struct PlumbDepthCamera {
  const float* rays;
  double rig_to_camera[16];
} PlumbDepthCamera;

/* What the capture still misses, in the wearer's terms (the widest run of headings with too
 * few points). */
typedef struct PlumbCoverage {
  size_t frames;
  size_t points;            /* fused so far, after merging */
  int32_t missing;          /* 0: every heading has enough */
  double missing_width_deg; /* how wide the widest missing view is */
  double turn_deg;          /* the turn to its centre from where the wearer looks: + is left */
} PlumbCoverage;

/* A capture of depth frames from `camera`, or (camera NULL) of points alone. */
PlumbError plumbCaptureNew(const PlumbDepthCamera* camera, PlumbCapture* capture);
void plumbCaptureRelease(PlumbCapture capture);
PlumbError plumbCaptureAddDepthFrame(PlumbCapture capture, const PlumbDepthFrame* frame);
/* One view of `count` points already in the world frame (x, y, z each), each with the sensor
 * position that saw it: a device's own depth points, a scene mesh sampled along its path. */
PlumbError plumbCaptureAddPoints(PlumbCapture capture, const float* points_xyz,
                                 const float* viewpoints_xyz, size_t count);
/* The headset's own mesh of the room (spatial mapping, a scene mesh) in the world frame:
 * `vertex_count` vertices (x, y, z each), `triangle_count` triangles (3 vertex indices each,
 * counter-clockwise seen from the front), and where known the sensor's path (`path_count`
 * positions, x, y, z each; NULL and 0 when unknown). Sampled every 2 cm; each sample is seen
 * from the nearest path position, or with no path from 1.5 m in front of its triangle. */
PlumbError plumbCaptureAddMesh(PlumbCapture capture, const float* vertices_xyz, size_t vertex_count,
                               const uint32_t* triangles, size_t triangle_count,
                               const float* path_xyz, size_t path_count);
PlumbError plumbCaptureGetCoverage(PlumbCapture capture, PlumbCoverage* coverage);
/* The same as a sentence to show ("turn left about 120 degrees and ..."); "" when complete. */
PlumbError plumbCaptureGetGuidance(PlumbCapture capture, const char** text);

/* ---- Registration ----------------------------------------------------------------------- */

/* What is known before registering. plumbPriorInit sets: any room, no pose (kidnapped). */
typedef struct PlumbPrior {
  int32_t workspace;      /* search this room alone; -1: every room */
  int32_t near_workspace; /* among twin rooms, this one (the room the wearer came from); -1 */
  int32_t has_pose;       /* non-zero: search near `bim_from_world` alone */
  double bim_from_world[16];
  float radius_m;    /* how far the headset may be from the place the pose gives (0.5) */
  float heading_deg; /* and how far turned (5) */
} PlumbPrior;
void plumbPriorInit(PlumbPrior* prior);

/* Registers what `capture` has fused so far against `pack`, kidnapped or (with `prior`) near
 * what is known. `progress` may be NULL. The result is made even when the registration is
 * refused: its status and reason say so. */
PlumbError plumbRegister(PlumbPack pack, PlumbCapture capture, const PlumbPrior* prior,
                         PlumbProgressFunction progress, void* user, PlumbResult* result);
void plumbResultRelease(PlumbResult result);

typedef struct PlumbResultInfo {
  int32_t status;    /* a PlumbStatus */
  int32_t workspace; /* -1 when none */
  double bim_from_world[16];
  double fitness;       /* share of the scan on the model */
  double inlier_rmse_m; /* over those points */
  double coverage;      /* share of the room near the headset the scan shows */
  double firmness;      /* how much of the fit a pose moved 10 cm or turned 2 degrees loses */
  double score;         /* what decides between candidates: 0.9 and above registers */
  double margin;        /* the lead over the runner-up, relative */
  int32_t searched_near_prior;
  double prior_moved_m;    /* how far the pose is from the prior's */
  double prior_turned_deg; /* and turned */
  size_t candidate_count;
  size_t twin_count; /* with twin rooms the prior cannot tell apart: each of them */
  size_t stage_count;
  double seconds;
} PlumbResultInfo;
PlumbError plumbResultGetInfo(PlumbResult result, PlumbResultInfo* info);
/* The room's name; why it is refused, for the wearer ("" when registered); what to do next. */
PlumbError plumbResultGetWorkspaceName(PlumbResult result, const char** name);
PlumbError plumbResultGetReason(PlumbResult result, const char** reason);
PlumbError plumbResultGetGuidance(PlumbResult result, const char** guidance);

typedef struct PlumbCandidate {
  int32_t workspace;
  double coarse_fitness;
  double fine_fitness; /* -1: the candidate did not reach the precision stage */
  double fine_coverage;
  double fine_score;
} PlumbCandidate;
/* Candidates best first. */
PlumbError plumbResultGetCandidate(PlumbResult result, size_t index, PlumbCandidate* candidate);

typedef struct PlumbTwin {
  int32_t workspace;
  double bim_from_world[16]; /* the pose were the headset in that room */
} PlumbTwin;
PlumbError plumbResultGetTwin(PlumbResult result, size_t index, PlumbTwin* twin);

/* One stage of the registration: its name (owned by the result), its time and its work by
 * PlumbWork kind. Stages 0 and 1 are the capture's: "fuse" (every frame fused so far) and
 * "features" (describing the scan); the searches, ICP and scoring follow. */
typedef struct PlumbStage {
  const char* name;
  double seconds;
  uint64_t work[PLUMB_WORK_KINDS];
} PlumbStage;
PlumbError plumbResultGetStage(PlumbResult result, size_t index, PlumbStage* stage);

/* ---- Walks: one recording through many rooms, registered as it is walked ----------------- */

/* A walk against `pack` with `camera`'s frames. `start` (may be NULL) says where it starts:
 * its workspace and near_workspace are taken, its pose not. The walk keeps the depth images
 * of the last seconds (the longest registration window, 12 s) and no more. */
PlumbError plumbWalkNew(PlumbPack pack, const PlumbDepthCamera* camera, const PlumbPrior* start,
                        PlumbWalk* walk);
void plumbWalkRelease(PlumbWalk walk);

/* What the walk shows after a frame. */
typedef struct PlumbWalkUpdate {
  int32_t registered; /* non-zero: this frame ended a registration (the last attempt) */
  int32_t has_pose;   /* non-zero: `bim_from_world` is the pose to show holograms with */
  double bim_from_world[16];
  size_t attempt_count;
} PlumbWalkUpdate;
/* The next frame; it must come after the last. A registration it triggers runs before this
 * returns (tens of milliseconds, a kidnapped one a few hundred). */
PlumbError plumbWalkAddDepthFrame(PlumbWalk walk, const PlumbDepthFrame* frame,
                                  PlumbWalkUpdate* update);

typedef struct PlumbWalkAttempt {
  size_t frame;       /* the window's last frame */
  size_t first_frame; /* its first */
  uint64_t timestamp;
  int32_t kidnapped; /* a search of every room, not near the walk's pose */
  int32_t accepted;  /* the walk took it (a first view waits for a second to agree) */
  int32_t status;    /* the geometry's PlumbStatus */
  int32_t workspace;
  double bim_from_world[16];
  double score;
  double moved_m, turned_deg; /* from the walk's pose: what tracking drifted */
  double walked_m;            /* along the walk, at `frame` */
  double seconds;
  const char* why;    /* "the walk's start", "walked 2.0 m", "entered A102 Living Room" */
  const char* reason; /* why not accepted, for the wearer; "" when accepted */
} PlumbWalkAttempt;
/* The strings are owned by the walk, valid until the next call on it. */
PlumbError plumbWalkGetAttempt(PlumbWalk walk, size_t index, PlumbWalkAttempt* attempt);

typedef struct PlumbWalkSummary {
  size_t frames;
  size_t attempts;
  size_t accepted;
  size_t segments; /* stretches from a registration to the next, a break or the end */
  size_t rooms;    /* visited, in the order entered */
  size_t breaks;   /* where tracking was lost or jumped */
  double seconds;  /* spent registering */
} PlumbWalkSummary;
/* Ends the walk: a last attempt when it never registered, the rooms visited listed. No frame
 * may follow. */
PlumbError plumbWalkFinish(PlumbWalk walk, PlumbWalkSummary* summary);
/* After plumbWalkFinish: the pose for reviewing frame `frame` (the registrations on both
 * sides of it), *has_pose 0 where the walk has none. */
PlumbError plumbWalkGetReviewPose(PlumbWalk walk, size_t frame, int32_t* has_pose,
                                  double bim_from_world[16]);

typedef struct PlumbRoomVisit {
  int32_t workspace;
  size_t frame; /* the first frame the walk's pose puts in it */
  uint64_t timestamp;
} PlumbRoomVisit;
PlumbError plumbWalkGetRoom(PlumbWalk walk, size_t index, PlumbRoomVisit* room);

/* ---- The session log: Plumb's record beside the recording --------------------------------- */

/* Appends to the log at `path` (plumb-session.log in the session folder), creating it. Each
 * record is framed, checksummed and flushed before the call returns. */
PlumbError plumbSessionLogOpen(const char* path, PlumbSessionLog* log);
void plumbSessionLogRelease(PlumbSessionLog log);
/* A record of the app's own: a JSON object with a string "type" ("time" is added). */
PlumbError plumbSessionLogAppendJson(PlumbSessionLog log, const char* json_object);
/* A "registration" record of `result`, as plumb review reads it. */
PlumbError plumbSessionLogAppendResult(PlumbSessionLog log, PlumbResult result);
/* A "walk registration" record of the walk's attempt `index`. */
PlumbError plumbSessionLogAppendWalkAttempt(PlumbSessionLog log, PlumbWalk walk, size_t index);

#ifdef __cplusplus
}
#endif

#endif /* PLUMB_PLUMB_H */
