#include "desktop/raycast/RayScene.h"

#include <algorithm>
#include <array>

#include <embree3/rtcore.h>

#include <string>

#include "desktop/raycast/TriangleDistance.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

void reportEmbreeError(void* /*user*/, RTCError code, const char* message) {
  // Embree calls this on internal errors; they surface as exceptions at the call site below.
  (void)code;
  (void)message;
}

struct ClosestQueryState {
  const TriangleMesh* mesh;
  ClosestPoint* result;
  int bestSide = 0;
  /// Sides (+1 front, -1 back) of the candidates met within kTieM of the best so far (a fixed
  /// ring: no allocation per query; coincident faces are few).
  std::array<std::pair<float, int>, 16> near{};
  std::size_t nearCount = 0;
};

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<ClosestQueryState*>(args->userPtr);
  const Triangle& t = state->mesh->triangles[args->primID];
  const Vec3f q(args->query->x, args->query->y, args->query->z);
  const Vec3f& a = state->mesh->vertices[t[0]];
  const Vec3f& b = state->mesh->vertices[t[1]];
  const Vec3f& c = state->mesh->vertices[t[2]];
  const Vec3f p = closestPointOnTriangle(q, a, b, c);
  const float d = (p - q).norm();
  if (d >= args->query->radius) return false;
  const float along = (b - a).cross(c - a).dot(q - p);
  const int side = along > 0 ? 1 : along < 0 ? -1 : 0;
  state->near[state->nearCount++ % state->near.size()] = {d, side};
  if (d < state->result->distance) {
    state->result->point = p;
    state->result->distance = d;
    state->result->triangle = args->primID;
    state->bestSide = side;
    args->query->radius = d + kTieM;
    return true;
  }
  return false;
}

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vec3f> unitNormals;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

RayScene::RayScene(const TriangleMesh& mesh) : mesh_(mesh), impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (impl_->device == nullptr)
    throw Error(ErrorCode::ExternalTool, {}, "cannot create the ray-casting device");
  rtcSetDeviceErrorFunction(impl_->device, reportEmbreeError, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  if (!mesh_.triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh_.vertices.data(), 0, sizeof(Vec3f), mesh_.vertices.size());
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh_.triangles.data(), 0, sizeof(Triangle), mesh_.triangles.size());
    rtcSetGeometryPointQueryFunction(geometry, closestPointCallback);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  const RTCError error = rtcGetDeviceError(impl_->device);
  if (error != RTC_ERROR_NONE) {
    throw Error(
        ErrorCode::ExternalTool, {},
        "building the ray-casting scene failed (Embree error " + std::to_string(int(error)) + ")");
  }
  impl_->unitNormals.resize(mesh_.triangles.size());
  for (std::size_t i = 0; i < mesh_.triangles.size(); ++i) {
    const Triangle& t = mesh_.triangles[i];
    const Vec3f& a = mesh_.vertices[t[0]];
    impl_->unitNormals[i] = (mesh_.vertices[t[1]] - a).cross(mesh_.vertices[t[2]] - a).normalized();
  }
}

RayScene::~RayScene() = default;

const Vec3f& RayScene::unitNormal(std::uint32_t t) const {
  return impl_->unitNormals[t];
}

RayHit RayScene::intersect(const Vec3f& origin, const Vec3f& direction, float maxDistance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = maxDistance;
  rh.ray.time = 0.0f;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit hit;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    hit.distance = rh.ray.tfar;
    hit.triangle = rh.hit.primID;
    hit.normal = impl_->unitNormals[rh.hit.primID];
  }
  return hit;
}

bool RayScene::occluded(const Vec3f& origin, const Vec3f& direction, float maxDistance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = origin.x();
  ray.org_y = origin.y();
  ray.org_z = origin.z();
  ray.dir_x = direction.x();
  ray.dir_y = direction.y();
  ray.dir_z = direction.z();
  ray.tnear = 0.0f;
  ray.tfar = maxDistance;
  ray.time = 0.0f;
  ray.mask = ~0u;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar < 0.0f;
}

ClosestPoint RayScene::closest(const Vec3f& query, float maxDistance) const {
  ClosestPoint result;
  ClosestQueryState state{&mesh_, &result, 0, {}, 0};
  RTCPointQuery pq;
  pq.x = query.x();
  pq.y = query.y();
  pq.z = query.z();
  pq.time = 0.0f;
  pq.radius = maxDistance;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &pq, &context, nullptr, &state);
  for (std::size_t i = 0; i < std::min(state.nearCount, state.near.size()); ++i) {
    const auto [d, side] = state.near[i];
    if (d <= result.distance + kTieM && side != 0 && side != state.bestSide)
      result.opposedTie = true;
  }
  return result;
}

}  // namespace plumb
