#include "core/ReviewJob.h"

#include "core/SessionInfo.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <cmath>

#include "desktop/export/PlyExport.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/raycast/RayScene.h"
#include "headset/common/Error.h"
#include "headset/session/SessionLog.h"

namespace plumb {
namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v, int digits = 4) {
  return QString::number(v, 'f', digits).toStdString();
}

QJsonObject elementJson(const ModelElement& m, const ElementReview& r, double flatnessSpacingM) {
  QJsonObject o{
      {"globalId", QString::fromStdString(m.globalId)},
      {"type", QString::fromStdString(m.type)},
      {"name", QString::fromStdString(m.name)},
      {"storey", QString::fromStdString(m.storey)},
      {"status", QString::fromLatin1(elementStatusName(r.status))},
      {"points", double(r.figures.points)},
      {"visibleAreaM2", r.visibleAreaM2},
      {"observedAreaM2", r.observedAreaM2},
      {"observedShare", r.observedShare},
      {"positionDeviationM", r.positionDeviationM},
      {"displacementM", QJsonArray{r.displacementM.x(), r.displacementM.y(), r.displacementM.z()}},
      {"medianSignedM", r.medianSignedM},
      {"meanAbsM", r.figures.meanAbsM},
      {"medianAbsM", r.figures.medianAbsM},
      {"p95AbsM", r.figures.p95AbsM},
      {"maxAbsM", r.figures.maxAbsM},
      {"biasM", r.figures.biasM},
      {"nominalSizeM", r.nominalSizeM},
      {"toleranceM", r.toleranceM},
      {"toleranceBasis", QString::fromStdString(r.toleranceBasis)},
      {"uncertaintyM", r.uncertaintyM},
      {"absorbedShare", r.absorbedShare},
      {"expectedSightLines", double(r.expectedRays)},
      {"throughSightLines", double(r.throughRays)}};
  if (r.flatness.gapM >= 0)
    o.insert(QStringLiteral("flatness"),
             QJsonObject{{"spacingM", flatnessSpacingM},
                         {"gapM", r.flatness.gapM},
                         {"noiseM", r.flatness.noiseM},
                         {"limitM", r.flatnessLimitM},
                         {"placements", double(r.flatness.placements)}});
  return o;
}

}  // namespace

Eigen::Matrix4d nudgedPose(const Eigen::Matrix4d& pose, const Vec3d& translationM, double yawDeg,
                           const Vec3d& pivot, double pitchDeg, double rollDeg) {
  Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
  turn.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Vec3d::UnitZ()) *
                                Eigen::AngleAxisd(pitchDeg * M_PI / 180.0, Vec3d::UnitX()) *
                                Eigen::AngleAxisd(rollDeg * M_PI / 180.0, Vec3d::UnitY()))
                                   .toRotationMatrix();
  turn.topRightCorner<3, 1>() = pivot - turn.topLeftCorner<3, 3>() * pivot + translationM;
  return turn * pose;
}

namespace {

/// The scan set level in the middle of a room: its centroid on the centroid of the room's
/// `probes` (pack frame, relative to `packOrigin`), world Y up turned to BIM Z up, no turn
/// about the vertical.
Eigen::Matrix4d roomPlacement(const FusedScan& fused, const Vec3d& packOrigin,
                              const std::vector<Vec3f>& roomProbes) {
  const Eigen::Matrix4d level = levelFromWorld().cast<double>();
  Vec3d scan = Vec3d::Zero();
  for (const Vec3f& p : fused.points) scan += (level * p.cast<double>().homogeneous()).head<3>();
  if (!fused.points.empty()) scan /= double(fused.points.size());
  Vec3d probes = Vec3d::Zero();
  for (const Vec3f& p : roomProbes) probes += p.cast<double>();
  if (!roomProbes.empty()) probes /= double(roomProbes.size());
  Eigen::Matrix4d move = Eigen::Matrix4d::Identity();
  move.topRightCorner<3, 1>() = packOrigin + probes - scan;
  return move * level;
}

// The pose set by hand replaces the engine's; the summary and, when asked, the log say so.
void applyManualPose(const ReviewRequest& request, RegisterOutcome& registration) {
  RegistrationResult& r = registration.registration.result;
  r.T_bim_from_world = *request.manualPose;
  r.status = RegistrationStatus::Registered;
  registration.method = AlignmentMethod::ByHand;
  registration.summary.insert(QStringLiteral("method"),
                              QLatin1String(alignmentMethodName(registration.method)));
  registration.summary.insert(QStringLiteral("status"), QStringLiteral("registered"));
  registration.summary.insert(QStringLiteral("T_bim_from_world"), rowMajor(r.T_bim_from_world));
  compareWithTruth(request.registration.sessionFolder, registration);
  if (request.recordManualPose)
    recordRegistration(request.registration.sessionFolder, r, registration.method);
}

}  // namespace

ReviewOutcome runReview(const ReviewRequest& request, const Progress& progress) {
  ReviewOutcome out;
  progress.update("reading model", 0.0);
  out.model = importModel(request.modelPath.toStdString(), ImportOptions{}, progress);
  RegisterRequest registration = request.registration;
  if (request.manualRoom) registration.keepWorkspace = request.manualRoom;  // its fit is shown
  out.registration = runRegister(registration, progress);
  if (request.manualRoom) {
    RegistrationResult& r = out.registration.registration.result;
    r.workspace = out.registration.keptWorkspace;
    r.workspaceName = out.registration.keptWorkspaceName;
    if (!request.manualPose) {
      ReviewRequest placed = request;
      placed.manualPose =
          roomPlacement(out.registration.registration.fused, out.registration.packOrigin,
                        out.registration.keptWorkspaceProbes);
      placed.recordManualPose = false;  // a start for the nudges, not a pose anyone chose
      applyManualPose(placed, out.registration);
    }
  }
  if (request.manualPose) applyManualPose(request, out.registration);
  const RegistrationResult& r = out.registration.registration.result;
  if (r.status != RegistrationStatus::Registered) {
    throw Error(ErrorCode::InvalidArgument, request.registration.sessionFolder.toStdString(),
                std::string("the session did not register (") + registrationStatusName(r.status) +
                    ": " + r.reason + "); deviations need a confident pose");
  }
  reviewPlacedCapture(out, out.registration.registration.fused, r.T_bim_from_world, request.review,
                      progress);
  // The registration the headset recorded, against the desktop's.
  QJsonObject recorded;
  const QString logPath =
      QDir(request.registration.sessionFolder).filePath(QString::fromLatin1(kSessionLogName));
  if (QFileInfo::exists(logPath)) {
    const SessionLog log = readSessionLog(logPath.toStdString());
    recorded.insert(QStringLiteral("records"), double(log.records.size()));
    if (!log.lost.empty())
      recorded.insert(QStringLiteral("lost"), QString::fromStdString(log.lost));
    for (const nlohmann::json& rec : log.records) {
      if (rec.value("type", "") != "session") continue;
      out.sessionStarted = rec.value("time", "");
      out.device = rec.value("device", "");
      break;
    }
    if (const auto rec = recordedRegistration(log)) {
      const PoseError e = poseError(rec->T_bim_from_world, r.T_bim_from_world,
                                    out.registration.registration.scan.headsetWorld);
      recorded.insert(QStringLiteral("time"), QString::fromStdString(rec->time));
      recorded.insert(QStringLiteral("translationM"), e.translationM);
      recorded.insert(QStringLiteral("rotationDeg"), e.rotationDeg);
      recorded.insert(QStringLiteral("agrees"), e.translationM <= request.agreeTranslationM &&
                                                    e.rotationDeg <= request.agreeRotationDeg);
    }
  }
  out.summary = reviewSummaryJson(out);
  out.summary.insert(QStringLiteral("registration"), out.registration.summary);
  out.summary.insert(QStringLiteral("recorded"), recorded);
  out.summary.insert(QStringLiteral("session"),
                     QJsonObject{{"started", QString::fromStdString(out.sessionStarted)},
                                 {"device", QString::fromStdString(out.device)}});
  return out;
}

void reviewPlacedCapture(ReviewOutcome& out, const FusedScan& fused,
                         const Eigen::Matrix4d& T_bim_from_world, const ReviewOptions& options,
                         const Progress& progress) {
  const auto toMesh = [&](const Vec3f& world) {
    const Eigen::Vector4d bim = T_bim_from_world * world.cast<double>().homogeneous();
    return Vec3f((bim.head<3>() - out.model.origin).cast<float>());
  };
  std::vector<Vec3f> points(fused.points.size()), viewpoints(fused.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = toMesh(fused.points[i]);
    viewpoints[i] = toMesh(fused.viewpoints[i]);
  }
  const RayScene scene(out.model.mesh);
  CaptureReview review = reviewCapture(out.model, scene, points, viewpoints, options, {}, progress);
  out.options = options;
  out.elements = std::move(review.elements);
  out.unexpected = std::move(review.unexpected);
  out.registrationUncertainty = review.registration;
  out.sensorCentre = Vec3f::Zero();
  for (const Vec3f& v : viewpoints) out.sensorCentre += v;
  if (!viewpoints.empty()) out.sensorCentre /= float(viewpoints.size());
  out.points = std::move(points);
  out.viewpoints = std::move(viewpoints);
  out.deviations = std::move(review.points);
}

QJsonObject reviewSummaryJson(const ReviewOutcome& out) {
  QJsonObject byStatus;
  QJsonArray flagged, elements;
  for (std::size_t e = 0; e < out.elements.size(); ++e) {
    const ElementReview& er = out.elements[e];
    if (!inView(er)) continue;
    const QString status = QString::fromLatin1(elementStatusName(er.status));
    byStatus.insert(status, byStatus.value(status).toInt() + 1);
    QJsonObject entry = elementJson(out.model.elements[e], er, out.options.flatnessSpacingM);
    if (e < out.elementRooms.size()) {
      QJsonArray rooms;
      for (int w : out.elementRooms[e])
        rooms.append(QString::fromStdString(out.roomNames.at(std::size_t(w))));
      entry.insert(QStringLiteral("seenFrom"), rooms);
    }
    elements.append(entry);
    if (er.status == ElementStatus::OutOfTolerance || er.status == ElementStatus::Missing ||
        er.status == ElementStatus::Uncertain)
      flagged.append(entry);
  }
  QJsonArray unexpected;
  for (const UnexpectedCluster& c : out.unexpected) {
    const Vec3d centre = c.centroid.cast<double>() + out.model.origin;
    unexpected.append(QJsonObject{
        {"points", double(c.points)},
        {"centroidBim", QJsonArray{centre.x(), centre.y(), centre.z()}},
        {"sizeM", QJsonArray{c.boundsMax.x() - c.boundsMin.x(), c.boundsMax.y() - c.boundsMin.y(),
                             c.boundsMax.z() - c.boundsMin.z()}}});
  }
  const PoseUncertainty& u = out.registrationUncertainty;
  const Eigen::Matrix3d translation = u.covariance.bottomRightCorner<3, 3>();
  return QJsonObject{
      {"tolerancePreset", QString::fromStdString(out.options.tolerances.name)},
      {"registrationUncertainty",
       QJsonObject{{"residualSigmaM", u.residualSigmaM},
                   {"correspondences", double(u.correspondences)},
                   {"translationSigmaM", std::sqrt(std::max(0.0, translation.trace()))},
                   {"minimumM", out.options.minUncertaintyM}}},
      {"modelElements", double(out.elements.size())},
      {"elements", elements},
      {"byStatus", byStatus},
      {"flagged", flagged},
      {"unexpected", unexpected}};
}

std::string seenFrom(const ReviewOutcome& review, std::size_t e) {
  std::string rooms;
  if (e >= review.elementRooms.size()) return rooms;
  for (int w : review.elementRooms[e]) {
    if (!rooms.empty()) rooms += "; ";
    rooms += review.roomNames.at(std::size_t(w));
  }
  return rooms;
}

bool inView(const ElementReview& r) {
  return r.status != ElementStatus::NotObserved || r.expectedRays > 0 || r.visibleAreaM2 > 0;
}

void writeReviewPly(const std::string& path, const ReviewOutcome& review,
                    const std::string& comment) {
  std::vector<Vec3f> kept;
  std::vector<float> deviation;
  std::vector<std::uint32_t> element;
  for (std::size_t i = 0; i < review.points.size(); ++i) {
    if (review.deviations[i].element == kNoElement) continue;
    kept.push_back(review.points[i]);
    deviation.push_back(review.deviations[i].signedM);
    element.push_back(review.deviations[i].element);
  }
  exportDeviationPly(path, kept, deviation, element, review.model.origin, comment);
}

std::string elementReviewCsv(const ReviewOutcome& review) {
  const Model& model = review.model;
  const std::vector<ElementReview>& elements = review.elements;
  const ReviewOptions& options = review.options;
  const bool walk = !review.elementRooms.empty();
  std::string out =
      "GlobalId,type,name,storey,points,visible_area_m2,observed_area_m2,observed_share,"
      "position_deviation_m,displacement_x_m,displacement_y_m,displacement_z_m,median_signed_m,"
      "mean_abs_m,median_abs_m,p95_abs_m,max_abs_m,bias_m,flatness_spacing_m,flatness_gap_m,"
      "flatness_noise_m,flatness_limit_m,nominal_size_m,tolerance_m,tolerance_basis,"
      "uncertainty_m,absorbed_share,status" +
      std::string(walk ? ",seen_from\n" : "\n");
  for (std::size_t e = 0; e < elements.size() && e < model.elements.size(); ++e) {
    const ElementReview& r = elements[e];
    if (!inView(r)) continue;
    const ModelElement& m = model.elements[e];
    const bool flat = r.flatness.gapM >= 0;
    out += csvField(m.globalId) + "," + csvField(m.type) + "," + csvField(m.name) + "," +
           csvField(m.storey) + "," + std::to_string(r.figures.points) + "," +
           number(r.visibleAreaM2, 3) + "," + number(r.observedAreaM2, 3) + "," +
           number(r.observedShare, 3) + "," + number(r.positionDeviationM) + "," +
           number(r.displacementM.x()) + "," + number(r.displacementM.y()) + "," +
           number(r.displacementM.z()) + "," + number(r.medianSignedM) + "," +
           number(r.figures.meanAbsM) + "," + number(r.figures.medianAbsM) + "," +
           number(r.figures.p95AbsM) + "," + number(r.figures.maxAbsM) + "," +
           number(r.figures.biasM) + "," + number(options.flatnessSpacingM, 2) + "," +
           (flat ? number(r.flatness.gapM) : std::string()) + "," +
           (flat ? number(r.flatness.noiseM) : std::string()) + "," +
           (r.flatnessLimitM > 0 ? number(r.flatnessLimitM) : std::string()) + "," +
           number(r.nominalSizeM, 3) + "," + number(r.toleranceM) + "," +
           csvField(r.toleranceBasis) + "," + number(r.uncertaintyM) + "," +
           number(r.absorbedShare, 3) + "," + csvField(elementStatusName(r.status));
    if (walk) out += "," + csvField(seenFrom(review, e));
    out += "\n";
  }
  return out;
}

}  // namespace plumb
