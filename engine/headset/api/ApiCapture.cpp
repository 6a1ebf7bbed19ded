// The C API's captures (plumb/plumb.h): depth frames or points fused as they arrive, and what
// the capture still misses.
#include <chrono>

#include "headset/api/ApiObjects.h"
#include "headset/capture/CaptureGuidance.h"
#include "headset/capture/MeshCapture.h"
#include "headset/common/Error.h"

namespace {

using plumb::api::guarded;
using plumb::api::require;
using Clock = std::chrono::steady_clock;

PlumbCaptureObject& captureOf(PlumbCapture capture) {
  require(capture, "the capture");
  return *capture;
}

/// Runs `fuse` on `capture`'s fusion, adding its time and work to the capture's.
template <typename Fuse>
void timed(PlumbCaptureObject& capture, Fuse&& fuse) {
  const auto start = Clock::now();
  const plumb::WorkTally before = plumb::workSoFar();
  fuse();
  capture.fuseWork += plumb::workSoFar() - before;
  capture.fuseSeconds += std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

extern "C" {

PlumbError plumbCaptureNew(const PlumbDepthCamera* camera, PlumbCapture* capture) {
  return guarded([&] {
    require(capture, "the capture to make");
    *capture = nullptr;
    auto object = std::make_unique<PlumbCaptureObject>();
    if (camera != nullptr) {
      plumb::api::takeCamera(*camera, object->lut, object->rig2cam);
      object->hasCamera = true;
    }
    *capture = object.release();
  });
}

void plumbCaptureRelease(PlumbCapture capture) {
  delete capture;
}

PlumbError plumbCaptureAddDepthFrame(PlumbCapture capture, const PlumbDepthFrame* frame) {
  return guarded([&] {
    PlumbCaptureObject& c = captureOf(capture);
    require(frame, "the frame");
    if (!c.hasCamera)
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "a capture made without a depth camera takes points, not depth frames");
    if (c.lastTimestamp && frame->timestamp <= *c.lastTimestamp)
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "the frame at " + std::to_string(frame->timestamp) +
                             " is not after the last (" + std::to_string(*c.lastTimestamp) + ")");
    const plumb::DepthFrame depth = plumb::api::depthFrameOf(*frame);
    timed(c, [&] { c.fusion.addFrame(depth, c.lut, c.rig2cam); });
    c.lastTimestamp = frame->timestamp;
  });
}

PlumbError plumbCaptureAddPoints(PlumbCapture capture, const float* pointsXyz,
                                 const float* viewpointsXyz, size_t count) {
  return guarded([&] {
    PlumbCaptureObject& c = captureOf(capture);
    if (count == 0) return;
    require(pointsXyz, "the points");
    require(viewpointsXyz, "the viewpoints");
    // Vec3f is three packed floats: the caller's arrays are read in place.
    static_assert(sizeof(plumb::Vec3f) == 3 * sizeof(float), "Vec3f is not packed");
    timed(c, [&] {
      c.fusion.addPoints(reinterpret_cast<const plumb::Vec3f*>(pointsXyz),
                         reinterpret_cast<const plumb::Vec3f*>(viewpointsXyz), count);
    });
  });
}

PlumbError plumbCaptureAddMesh(PlumbCapture capture, const float* verticesXyz, size_t vertexCount,
                               const uint32_t* triangles, size_t triangleCount,
                               const float* pathXyz, size_t pathCount) {
  return guarded([&] {
    PlumbCaptureObject& c = captureOf(capture);
    if (triangleCount == 0) return;
    require(verticesXyz, "the mesh's vertices");
    require(triangles, "the mesh's triangles");
    if (pathCount > 0) require(pathXyz, "the sensor's path");
    plumb::MeshCapture mesh;
    mesh.mesh.vertices.reserve(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v)
      mesh.mesh.vertices.emplace_back(verticesXyz[3 * v], verticesXyz[3 * v + 1],
                                      verticesXyz[3 * v + 2]);
    mesh.mesh.triangles.reserve(triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
      mesh.mesh.triangles.push_back({triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]});
    for (std::size_t p = 0; p < pathCount; ++p)
      mesh.path.push_back(
          {0, plumb::Vec3d(pathXyz[3 * p], pathXyz[3 * p + 1], pathXyz[3 * p + 2])});
    timed(c, [&] { plumb::addMeshCapture(mesh, c.fusion); });
  });
}

PlumbError plumbCaptureGetCoverage(PlumbCapture capture, PlumbCoverage* coverage) {
  return guarded([&] {
    const PlumbCaptureObject& c = captureOf(capture);
    require(coverage, "the coverage");
    const plumb::FusedScan fused = c.fusion.coverage();
    *coverage = PlumbCoverage{};
    coverage->frames = fused.framesUsed;
    coverage->points = c.fusion.pointCount();
    const std::optional<plumb::MissingView> missing =
        plumb::widestMissingView(fused, plumb::FusionOptions{}.sectorMinPoints);
    if (missing) {
      coverage->missing = 1;
      coverage->missing_width_deg = missing->widthDeg;
      coverage->turn_deg = missing->turnDeg;
    }
  });
}

PlumbError plumbCaptureGetGuidance(PlumbCapture capture, const char** text) {
  return guarded([&] {
    PlumbCaptureObject& c = captureOf(capture);
    require(text, "the text");
    c.guidance = plumb::liveGuidance(c.fusion);
    *text = c.guidance.c_str();
  });
}

}  // extern "C"
