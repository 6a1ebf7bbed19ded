#include "core/SessionReplay.h"

#include <QJsonArray>

#include "core/SessionInfo.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

QJsonObject difference(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& reference,
                       const Vec3d& headsetWorld) {
  const PoseError e = poseError(estimate, reference, headsetWorld);
  return QJsonObject{{"translationM", e.translationM}, {"rotationDeg", e.rotationDeg}};
}

}  // namespace

QJsonObject replaySession(const ReplayRequest& request, const Progress& progress) {
  progress.update("reading pack", 0.0);
  const PackFile file(request.packPath.toStdString(), registrationPackLoad(request.options));
  const RegistrationModel model(file.pack(), request.options, &file);
  progress.update("reading recording", 0.0);
  const RecordingReader recording(request.sessionFolder.toStdString());
  const int frames = int(recording.frameCount());
  const int last = request.lastFrame < 0 ? frames - 1 : request.lastFrame;
  if (request.firstFrame < 0 || request.firstFrame > last || last >= frames || request.step < 1)
    throw Error(ErrorCode::InvalidArgument, request.sessionFolder.toStdString(),
                "frames " + std::to_string(request.firstFrame) + " to " + std::to_string(last) +
                    " in steps of " + std::to_string(request.step) + " are not within its " +
                    std::to_string(frames) + " frames");
  const std::optional<RecordedRegistration> recorded = recordedRegistration(request.sessionFolder);
  const std::optional<Eigen::Matrix4d> truth = sessionTruthPose(request.sessionFolder);
  const std::uint64_t t0 = recording.timestamp(std::size_t(request.firstFrame));
  // One fusion grows frame by frame, as on the headset: each step adds its frames to what the
  // steps before fused, and no frame is held once fused.
  ScanFusion fusion(request.fusion);
  QJsonArray steps;
  QJsonObject final;
  int firstRegistered = -1;
  Eigen::Matrix4d finalPose = Eigen::Matrix4d::Identity();
  Vec3d finalHeadset = Vec3d::Zero();
  bool finalRegistered = false;
  for (int upTo = request.firstFrame; upTo <= last;) {
    const int next = std::min(last, upTo + request.step - 1);
    for (int f = upTo; f <= next; ++f)
      fusion.addFrame(recording.frame(std::size_t(f)), recording.lut(), recording.rig2cam());
    progress.update("replaying frame " + std::to_string(next),
                    double(next - request.firstFrame + 1) / double(last - request.firstFrame + 1));
    FusedScan fused = fusion.result();
    const SessionRegistration s =
        registerFusedScan(model, std::move(fused), 0.0, request.options, {});
    const RegistrationResult& r = s.result;
    const Eigen::Vector3d head = recording.rig2world(std::size_t(next)).topRightCorner<3, 1>();
    QJsonObject step{{"frame", next},
                     {"framesUsed", next - request.firstFrame + 1},
                     {"timeS", double(recording.timestamp(std::size_t(next)) - t0) / 1e7},
                     {"headWorld", QJsonArray{head.x(), head.y(), head.z()}},
                     {"status", QString::fromLatin1(registrationStatusName(r.status))},
                     {"workspaceName", QString::fromStdString(r.workspaceName)},
                     {"fitness", r.fitness},
                     {"margin", r.margin},
                     {"reason", QString::fromStdString(r.reason)}};
    const bool registered = r.status == RegistrationStatus::Registered;
    if (registered) {
      if (firstRegistered < 0) firstRegistered = next;
      if (recorded)
        step.insert(
            QStringLiteral("toRecorded"),
            difference(r.T_bim_from_world, recorded->T_bim_from_world, s.scan.headsetWorld));
      if (truth)
        step.insert(QStringLiteral("toTruth"),
                    difference(r.T_bim_from_world, *truth, s.scan.headsetWorld));
    }
    steps.append(step);
    final = step;
    finalRegistered = registered;
    finalPose = r.T_bim_from_world;
    finalHeadset = s.scan.headsetWorld;
    upTo = next + 1;
  }
  QJsonObject out{{"session", request.sessionFolder},
                  {"frames", frames},
                  {"firstFrame", request.firstFrame},
                  {"lastFrame", last},
                  {"steps", steps},
                  {"final", final},
                  {"firstRegisteredFrame", firstRegistered}};
  if (recorded) {
    out.insert(QStringLiteral("recorded"),
               QJsonObject{{"time", QString::fromStdString(recorded->time)},
                           {"method", QString::fromStdString(recorded->method)},
                           {"workspaceName", QString::fromStdString(recorded->workspaceName)}});
    // The desktop confirms the headset's pose, or says by how much it differs.
    bool agrees = false;
    if (finalRegistered) {
      const PoseError e = poseError(finalPose, recorded->T_bim_from_world, finalHeadset);
      agrees =
          e.translationM <= request.agreeTranslationM && e.rotationDeg <= request.agreeRotationDeg;
    }
    out.insert(QStringLiteral("agrees"), agrees);
  }
  return out;
}

}  // namespace plumb
