/* The C API as a C99 program sees it (plumb/plumb.h): the header compiles alone with
 * -std=c99 -pedantic-errors, every function it declares links, and the calls that need no
 * pack behave as documented: errors by code with a message naming the file, NULL handles
 * refused, a capture of points fused, a session log written. Registration itself is tested
 * from C++ against the engine (PlumbApiRegistrationTest, CrossTargetRegistrationTest).
 *
 * Usage: headset_c_api_test SCRATCH_FILE (a path the session log may be written to). */
#include <plumb/plumb.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(condition)                                                \
  do {                                                                  \
    if (!(condition)) {                                                 \
      fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #condition); \
      ++failures;                                                       \
    }                                                                   \
  } while (0)

/* Every function of the header, so that the link fails when one is not defined. */
typedef void (*AnyFunction)(void);
static const AnyFunction everyFunction[] = {
    (AnyFunction)plumbApiVersion,           (AnyFunction)plumbErrorName,
    (AnyFunction)plumbLastErrorMessage,     (AnyFunction)plumbSetWorkerThreads,
    (AnyFunction)plumbPackOpen,             (AnyFunction)plumbPackOpenMemory,
    (AnyFunction)plumbPackRelease,          (AnyFunction)plumbPackGetWorkspaceCount,
    (AnyFunction)plumbPackGetWorkspaceName, (AnyFunction)plumbCaptureNew,
    (AnyFunction)plumbCaptureRelease,       (AnyFunction)plumbCaptureAddDepthFrame,
    (AnyFunction)plumbCaptureAddPoints,     (AnyFunction)plumbCaptureAddMesh,
    (AnyFunction)plumbCaptureGetCoverage,
    (AnyFunction)plumbCaptureGetGuidance,   (AnyFunction)plumbPriorInit,
    (AnyFunction)plumbRegister,             (AnyFunction)plumbResultRelease,
    (AnyFunction)plumbResultGetInfo,        (AnyFunction)plumbResultGetWorkspaceName,
    (AnyFunction)plumbResultGetReason,      (AnyFunction)plumbResultGetGuidance,
    (AnyFunction)plumbResultGetCandidate,   (AnyFunction)plumbResultGetTwin,
    (AnyFunction)plumbResultGetStage,       (AnyFunction)plumbWalkNew,
    (AnyFunction)plumbWalkRelease,          (AnyFunction)plumbWalkAddDepthFrame,
    (AnyFunction)plumbWalkGetAttempt,       (AnyFunction)plumbWalkFinish,
    (AnyFunction)plumbWalkGetReviewPose,    (AnyFunction)plumbWalkGetRoom,
    (AnyFunction)plumbSessionLogOpen,       (AnyFunction)plumbSessionLogRelease,
    (AnyFunction)plumbSessionLogAppendJson, (AnyFunction)plumbSessionLogAppendResult,
    (AnyFunction)plumbSessionLogAppendWalkAttempt};

static int contains(const char* text, const char* part) {
  return text != NULL && strstr(text, part) != NULL;
}

static void checkErrors(void) {
  PlumbPack pack = NULL;
  const unsigned char garbage[64] = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'a', 'c', 'k'};
  CHECK(plumbPackOpen("no-such-folder/site.plumbpack", &pack) == PLUMB_ERROR_FILE_NOT_FOUND);
  CHECK(pack == NULL);
  CHECK(contains(plumbLastErrorMessage(), "no-such-folder/site.plumbpack"));
  CHECK(plumbPackOpen(NULL, &pack) == PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(contains(plumbLastErrorMessage(), "NULL"));
  CHECK(plumbPackOpenMemory(garbage, sizeof garbage, "uploaded.plumbpack", &pack) != PLUMB_OK);
  CHECK(pack == NULL);
  CHECK(contains(plumbLastErrorMessage(), "uploaded.plumbpack"));
  {
    size_t count = 7;
    CHECK(plumbPackGetWorkspaceCount(NULL, &count) == PLUMB_ERROR_INVALID_ARGUMENT);
    CHECK(count == 7);
  }
  CHECK(strcmp(plumbErrorName(PLUMB_OK), "ok") == 0);
  CHECK(strcmp(plumbErrorName(PLUMB_ERROR_TRUNCATED), "truncated") == 0);
  CHECK(plumbSetWorkerThreads(-1) == PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(plumbSetWorkerThreads(1) == PLUMB_OK);
  CHECK(plumbSetWorkerThreads(0) == PLUMB_OK);
  /* Releasing nothing is nothing. */
  plumbPackRelease(NULL);
  plumbCaptureRelease(NULL);
  plumbResultRelease(NULL);
  plumbWalkRelease(NULL);
  plumbSessionLogRelease(NULL);
}

/* A box room's walls seen from its middle, 1 cm apart: one view. */
static size_t roomView(float* points, float* viewpoints, size_t capacity) {
  size_t n = 0;
  int side, i, j;
  for (side = 0; side < 4; ++side) {
    for (i = 0; i < 300; ++i) {
      for (j = 0; j < 200; ++j) {
        const float along = -1.5f + 0.01f * (float)i, up = 0.01f * (float)j;
        float x = 0, z = 0;
        if (n >= capacity) return n;
        if (side == 0) { x = along; z = -1.5f; }
        if (side == 1) { x = along; z = 1.5f; }
        if (side == 2) { x = -1.5f; z = along; }
        if (side == 3) { x = 1.5f; z = along; }
        points[3 * n] = x;
        points[3 * n + 1] = up;
        points[3 * n + 2] = z;
        viewpoints[3 * n] = 0;
        viewpoints[3 * n + 1] = 1.6f;
        viewpoints[3 * n + 2] = 0;
        ++n;
      }
    }
  }
  return n;
}

static void checkPointCapture(void) {
  PlumbCapture capture = NULL;
  PlumbCoverage coverage;
  const char* guidance = NULL;
  const size_t capacity = 4 * 300 * 200;
  float* points = malloc(3 * capacity * sizeof(float));
  float* viewpoints = malloc(3 * capacity * sizeof(float));
  PlumbDepthFrame frame;
  size_t n;
  CHECK(points != NULL && viewpoints != NULL);
  if (points == NULL || viewpoints == NULL) return;
  n = roomView(points, viewpoints, capacity);
  CHECK(plumbCaptureNew(NULL, &capture) == PLUMB_OK);
  CHECK(plumbCaptureAddPoints(capture, points, viewpoints, n) == PLUMB_OK);
  CHECK(plumbCaptureGetCoverage(capture, &coverage) == PLUMB_OK);
  CHECK(coverage.frames == 1);
  /* Merged on 3.75 cm voxels: far fewer than given, and more than the walls' area needs. */
  CHECK(coverage.points > 5000 && coverage.points < n / 4);
  /* Seen all round from the middle: nothing missing. */
  CHECK(coverage.missing == 0);
  CHECK(plumbCaptureGetGuidance(capture, &guidance) == PLUMB_OK);
  CHECK(guidance != NULL && guidance[0] == '\0');
  /* A capture without a camera takes no depth frame. */
  memset(&frame, 0, sizeof frame);
  frame.depth_mm = (const uint16_t*)points;
  CHECK(plumbCaptureAddDepthFrame(capture, &frame) == PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(contains(plumbLastErrorMessage(), "without a depth camera"));
  CHECK(plumbCaptureAddPoints(capture, NULL, viewpoints, n) == PLUMB_ERROR_INVALID_ARGUMENT);
  plumbCaptureRelease(capture);
  free(points);
  free(viewpoints);
}

/* A 4 x 3 m room of 2.5 m, its six faces wound towards its middle, given as a device's mesh:
 * fused whole, and a triangle naming a vertex the mesh has not is refused. */
static void checkMeshCapture(void) {
  static const float x = 2.0f, y = 1.25f, z = 1.5f;
  const float vertices[8 * 3] = {-x, -y, -z, x, -y, -z, x, y, -z, -x, y, -z,
                                 -x, -y, z,  x, -y, z,  x, y, z,  -x, y, z};
  const uint32_t triangles[12 * 3] = {0, 1, 2, 0, 2, 3, 5, 4, 7, 5, 7, 6, 4, 0, 3, 4, 3, 7,
                                      1, 5, 6, 1, 6, 2, 3, 2, 6, 3, 6, 7, 4, 5, 1, 4, 1, 0};
  const float path[3] = {0.2f, 0.3f, 0.1f};
  const uint32_t wrong[3] = {0, 1, 8};
  PlumbCapture capture = NULL;
  PlumbCoverage coverage;
  CHECK(plumbCaptureNew(NULL, &capture) == PLUMB_OK);
  CHECK(plumbCaptureAddMesh(capture, vertices, 8, triangles, 12, path, 1) == PLUMB_OK);
  CHECK(plumbCaptureGetCoverage(capture, &coverage) == PLUMB_OK);
  CHECK(coverage.frames == 1);
  CHECK(coverage.points > 30000);
  CHECK(plumbCaptureAddMesh(capture, vertices, 8, wrong, 1, NULL, 0) ==
        PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(contains(plumbLastErrorMessage(), "beyond the mesh's 8"));
  plumbCaptureRelease(capture);
}

static void checkPrior(void) {
  PlumbPrior prior;
  plumbPriorInit(&prior);
  CHECK(prior.workspace == -1 && prior.near_workspace == -1 && prior.has_pose == 0);
  CHECK(prior.bim_from_world[0] == 1.0 && prior.bim_from_world[5] == 1.0 &&
        prior.bim_from_world[3] == 0.0);
  CHECK(fabs(prior.radius_m - 0.5f) < 1e-6 && fabs(prior.heading_deg - 5.0f) < 1e-6);
}

static void checkSessionLog(const char* path) {
  PlumbSessionLog log = NULL;
  FILE* written;
  long size;
  remove(path);
  CHECK(plumbSessionLogOpen(path, &log) == PLUMB_OK);
  CHECK(plumbSessionLogAppendJson(log, "{\"type\": \"note\", \"text\": \"a crack\"}") == PLUMB_OK);
  CHECK(plumbSessionLogAppendJson(log, "{\"text\": \"no type\"}") == PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(plumbSessionLogAppendJson(log, "{not json") == PLUMB_ERROR_INVALID_ARGUMENT);
  CHECK(plumbSessionLogAppendResult(log, NULL) == PLUMB_ERROR_INVALID_ARGUMENT);
  plumbSessionLogRelease(log);
  written = fopen(path, "rb");
  CHECK(written != NULL);
  if (written == NULL) return;
  fseek(written, 0, SEEK_END);
  size = ftell(written);
  fclose(written);
  /* One record: its 12-byte frame and the JSON with the time added. */
  CHECK(size > 12 + 40 && size < 200);
  CHECK(plumbSessionLogOpen("no-such-folder/plumb-session.log", &log) != PLUMB_OK);
  CHECK(contains(plumbLastErrorMessage(), "no-such-folder/plumb-session.log"));
  remove(path);
}

int main(int argc, char** argv) {
  size_t k;
  if (argc != 2) {
    fprintf(stderr, "usage: %s SCRATCH_FILE\n", argv[0]);
    return 2;
  }
  for (k = 0; k < sizeof everyFunction / sizeof everyFunction[0]; ++k)
    CHECK(everyFunction[k] != NULL);
  CHECK(plumbApiVersion() == PLUMB_API_VERSION);
  checkErrors();
  checkPointCapture();
  checkMeshCapture();
  checkPrior();
  checkSessionLog(argv[1]);
  if (failures == 0) printf("the C API as C99 sees it: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
