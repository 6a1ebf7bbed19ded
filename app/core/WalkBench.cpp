#include "core/WalkBench.h"

#include "core/WalkReviewJob.h"

#include <QDir>
#include <QJsonArray>
#include <filesystem>
#include <sstream>

#include "core/RegistrationBench.h"
#include "core/SimulateJob.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/sim/WalkSimulator.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

/// The walk `seed` simulated into `folder` with its truth.json.
WalkBenchWalk simulateInto(const Model& model, const Pack& pack, const WalkBenchRequest& request,
                           std::uint64_t seed, const QString& folder) {
  WalkOptions o;
  o.route.minLengthM = request.lengthM;
  o.route.minRooms = request.rooms;
  o.route.seed = seed;
  o.motion.frameRateHz = request.frameRateHz;
  o.asBuilt = request.asBuilt;
  o.seed = seed;
  const WalkTruth truth = writeSimulatedWalk(model, pack, o, folder, {});
  return {seed,
          truth.route.lengthM,
          int(truth.route.rooms.size()),
          int(truth.jumps.size()),
          truth.driftPercent,
          truth.endDriftM};
}

/// `plumb register`'s arguments for the walk in `folder` by the method `tracking` runs.
QStringList walkArguments(const WalkBenchRequest& request, const QString& folder,
                          const WalkTrackingOptions& tracking) {
  QStringList args{QStringLiteral("--walk"), QStringLiteral("--pack"), request.packPath,
                   QStringLiteral("--session"), folder};
  if (!tracking.reregister) args << QStringLiteral("--single");
  return args;
}

template <typename Get>
std::vector<double> pooled(const std::vector<WalkAccuracy>& walks, Get get) {
  std::vector<double> all;
  for (const WalkAccuracy& w : walks) {
    const std::vector<double>& v = get(w);
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}

/// The walk's review against a review from the truth's poses (made once), into `accuracy`: in
/// the refined poses, and in the walk registration's own. A walk that never registered has an
/// empty review: the elements in view in the truth's count as differing.
void reviewInto(WalkAccuracy& accuracy, Model& model, const RecordingReader& reader,
                const PackFile& file, const WalkRegistration& walk, const WalkTruthPoses& truth) {
  const WalkTruthReview truthReview = reviewFromTruth(model, reader, truth, ReviewRequest{}, {});
  WalkReviewOptions options;
  const WalkPoseReview refined =
      reviewWalkPoses(model, reader, file, walk, &truthReview, ReviewRequest{}, options, {});
  options.refine = false;
  const WalkPoseReview unrefined =
      reviewWalkPoses(model, reader, file, walk, &truthReview, ReviewRequest{}, options, {});
  accuracy.refinedTErrM = refined.poseTErrM;
  if (refined.verdicts) {
    accuracy.reviewElements = refined.verdicts->elements;
    accuracy.reviewSame = refined.verdicts->same;
  }
  if (unrefined.verdicts) accuracy.unrefinedReviewSame = unrefined.verdicts->same;
}

}  // namespace

QJsonObject WalkBenchMethod::json() const {
  const std::vector<double> t = pooled(
      walks, [](const WalkAccuracy& w) -> const auto& { return w.roomTErrM; });
  const std::vector<double> r = pooled(
      walks, [](const WalkAccuracy& w) -> const auto& { return w.roomRErrDeg; });
  const std::vector<double> review = pooled(
      walks, [](const WalkAccuracy& w) -> const auto& { return w.reviewTErrM; });
  const std::vector<double> ms = pooled(
      walks, [](const WalkAccuracy& w) -> const auto& { return w.registerMs; });
  int wrong = 0, registrations = 0, entered = 0, withoutPose = 0, elements = 0, same = 0,
      unrefinedSame = 0;
  for (const WalkAccuracy& w : walks) {
    wrong += w.wrongRegistrations;
    registrations += w.registrations;
    entered += w.roomsEntered;
    withoutPose += w.roomsWithoutPose;
    elements += w.reviewElements;
    same += w.reviewSame;
    unrefinedSame += w.unrefinedReviewSame;
  }
  QJsonObject out{{"walks", double(walks.size())},
                  {"rooms_entered", entered},
                  {"rooms_without_pose", withoutPose},
                  {"median_room_t_err_m", quantile(t, 0.5)},
                  {"p95_room_t_err_m", quantile(t, 0.95)},
                  {"median_room_r_err_deg", quantile(r, 0.5)},
                  {"p95_room_r_err_deg", quantile(r, 0.95)},
                  {"median_review_t_err_m", quantile(review, 0.5)},
                  {"p95_review_t_err_m", quantile(review, 0.95)},
                  {"registrations", registrations},
                  {"wrong_reregistrations", wrong},
                  {"median_reregister_ms", quantile(ms, 0.5)},
                  {"p95_reregister_ms", quantile(ms, 0.95)},
                  {"peak_rss_mb", peakRssMb}};
  if (elements > 0) {
    const std::vector<double> refined = pooled(
        walks, [](const WalkAccuracy& w) -> const auto& { return w.refinedTErrM; });
    out.insert(QStringLiteral("review_elements"), elements);
    out.insert(QStringLiteral("review_same_verdicts"), same);
    out.insert(QStringLiteral("review_same_share"), double(same) / elements);
    out.insert(QStringLiteral("unrefined_review_same_share"), double(unrefinedSame) / elements);
    out.insert(QStringLiteral("median_refined_t_err_m"), quantile(refined, 0.5));
    out.insert(QStringLiteral("p95_refined_t_err_m"), quantile(refined, 0.95));
  }
  return out;
}

QJsonObject WalkBenchOutcome::json() const {
  QJsonObject methodsJson;
  for (const WalkBenchMethod& m : methods)
    methodsJson.insert(QString::fromStdString(m.name), m.json());
  QJsonArray walksJson;
  for (const WalkBenchWalk& w : walks)
    walksJson.append(QJsonObject{{"seed", double(w.seed)},
                                 {"lengthM", w.lengthM},
                                 {"rooms", w.rooms},
                                 {"jumps", w.jumps},
                                 {"driftPercent", w.driftPercent},
                                 {"endDriftM", w.endDriftM}});
  return {{"methods", methodsJson}, {"walks", walksJson}};
}

std::string WalkBenchOutcome::csv() const {
  std::ostringstream out;
  out << "seed,method,length_m,rooms,jumps,drift_percent,rooms_entered,rooms_without_pose,"
         "median_room_t_err_m,p95_room_t_err_m,median_review_t_err_m,registrations,"
         "wrong_registrations,median_register_ms\n";
  for (const WalkBenchMethod& m : methods) {
    for (std::size_t k = 0; k < m.walks.size() && k < walks.size(); ++k) {
      const WalkAccuracy& a = m.walks[k];
      const WalkBenchWalk& w = walks[k];
      out << w.seed << ',' << m.name << ',' << w.lengthM << ',' << w.rooms << ',' << w.jumps << ','
          << w.driftPercent << ',' << a.roomsEntered << ',' << a.roomsWithoutPose << ','
          << quantile(a.roomTErrM, 0.5) << ',' << quantile(a.roomTErrM, 0.95) << ','
          << quantile(a.reviewTErrM, 0.5) << ',' << a.registrations << ',' << a.wrongRegistrations
          << ',' << quantile(a.registerMs, 0.5) << '\n';
    }
  }
  return out.str();
}

WalkBenchOutcome runWalkBench(const WalkBenchRequest& request, const Progress& progress) {
  progress.update("reading model", 0.0);
  Model model = importModel(request.modelPath.toStdString(), ImportOptions{}, progress);
  const PackFile file(request.packPath.toStdString(), registrationPackLoad(RegistrationOptions{}));
  const Pack& pack = file.pack();
  const Pack full = readPackFile(request.packPath.toStdString());
  const RegistrationOptions options;
  const RegistrationModel engine(pack, options, &file);
  WalkBenchOutcome out;
  out.methods = {{"plumb", {}, 0.0}, {"single", {}, 0.0}};
  QDir().mkpath(request.workFolder);
  for (int k = 0; k < request.walks; ++k) {
    const std::uint64_t seed = request.seed + std::uint64_t(k);
    const QString folder = QDir(request.workFolder).filePath(QStringLiteral("walk%1").arg(seed));
    std::error_code ec;
    std::filesystem::remove_all(folder.toStdString(), ec);
    progress.update("simulating walk " + std::to_string(k + 1), double(k) / request.walks);
    out.walks.push_back(simulateInto(model, full, request, seed, folder));
    const std::optional<WalkTruthPoses> truth = readWalkTruth(folder);
    const RecordingReader reader(folder.toStdString());
    for (WalkBenchMethod& m : out.methods) {
      progress.update("registering walk " + std::to_string(k + 1) + " (" + m.name + ")",
                      double(k) / request.walks);
      WalkTrackingOptions tracking = request.tracking;
      tracking.reregister = m.name == "plumb";
      const WalkRegistration walk = registerWalk(reader, engine, options, tracking);
      m.walks.push_back(walkAccuracy(walk, *truth, !tracking.reregister));
      if (request.review && tracking.reregister)
        reviewInto(m.walks.back(), model, reader, file, walk, *truth);
      if (k < request.memoryWalks && !request.plumbExecutable.isEmpty())
        m.peakRssMb =
            std::max(m.peakRssMb, registerProcessPeakMb(request.plumbExecutable,
                                                        walkArguments(request, folder, tracking)));
    }
    if (!request.keepWalks) std::filesystem::remove_all(folder.toStdString(), ec);
  }
  return out;
}

}  // namespace plumb
