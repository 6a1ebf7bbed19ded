#include <QJsonObject>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/RegisterJob.h"
#include "core/RegistrationBench.h"
#include "core/WalkJob.h"

namespace plumb::cli {
namespace {

void printResult(const RegisterOutcome& outcome) {
  const RegistrationResult& r = outcome.registration.result;
  printLine(QStringLiteral("Status: %1%2")
                .arg(QString::fromLatin1(registrationStatusName(r.status)),
                     r.reason.empty()
                         ? QString()
                         : QStringLiteral(" (%1)").arg(QString::fromStdString(r.reason))));
  printLine(QStringLiteral("Room: %1 (workspace %2)   fitness %3   RMSE %4 m   margin %5")
                .arg(QString::fromStdString(r.workspaceName))
                .arg(r.workspace)
                .arg(r.fitness, 0, 'f', 3)
                .arg(r.inlierRmse, 0, 'f', 4)
                .arg(r.margin, 0, 'f', 3));
  printLine(QStringLiteral("Registration: %1 ms (features %2 ms)")
                .arg((outcome.registration.scan.seconds + r.totalSeconds) * 1000, 0, 'f', 0)
                .arg(outcome.registration.scan.seconds * 1000, 0, 'f', 0));
  if (r.searchedNearPrior)
    printLine(QStringLiteral("From the expected pose: %1 cm, %2 deg")
                  .arg(r.priorMovedM * 100, 0, 'f', 1)
                  .arg(r.priorTurnedDeg, 0, 'f', 2));
  if (outcome.errorToTruth)
    printLine(QStringLiteral("Against truth.json: %1 cm, %2 deg")
                  .arg(outcome.errorToTruth->translationM * 100, 0, 'f', 2)
                  .arg(outcome.errorToTruth->rotationDeg, 0, 'f', 3));
}

void printWalk(const RegisterWalkOutcome& outcome) {
  const WalkRegistration& w = outcome.walk;
  printLine(QStringLiteral("Walk: %1 frames, %2 m, %3 tracking breaks; %4 of %5 registrations "
                           "accepted, in %6 s")
                .arg(w.odometry.timestamps.size())
                .arg(w.odometry.walkedM.empty() ? 0.0 : w.odometry.walkedM.back(), 0, 'f', 1)
                .arg(w.odometry.breaks.size())
                .arg(w.accepted())
                .arg(w.attempts.size())
                .arg(w.seconds, 0, 'f', 1));
  for (const WalkAttempt& a : w.attempts)
    printLine(
        QStringLiteral("  frame %1 (%2 m, %3): %4 %5%6, %7 ms")
            .arg(a.frame)
            .arg(a.walkedM, 0, 'f', 1)
            .arg(QString::fromStdString(a.why))
            .arg(a.kidnapped ? QStringLiteral("kidnapped") : QStringLiteral("near the pose"))
            .arg(a.accepted ? QString::fromStdString(a.workspaceName) : QStringLiteral("refused"))
            .arg(a.accepted ? QStringLiteral(", moved %1 cm").arg(a.movedM * 100, 0, 'f', 1)
                            : QStringLiteral(": ") + QString::fromStdString(a.reason))
            .arg(a.seconds * 1000, 0, 'f', 0));
  QStringList rooms;
  for (const WalkRoomVisit& r : w.rooms) rooms << QString::fromStdString(r.name);
  printLine(QStringLiteral("Rooms visited: %1").arg(rooms.join(QStringLiteral(", "))));
  if (outcome.accuracy) {
    const WalkAccuracy& a = *outcome.accuracy;
    printLine(QStringLiteral("Against truth.json, at the %1 rooms entered: median %2 cm, p95 %3 "
                             "cm, %4 without a pose; %5 of %6 registrations wrong")
                  .arg(a.roomsEntered)
                  .arg(100 * quantile(a.roomTErrM, 0.5), 0, 'f', 2)
                  .arg(100 * quantile(a.roomTErrM, 0.95), 0, 'f', 2)
                  .arg(a.roomsWithoutPose)
                  .arg(a.wrongRegistrations)
                  .arg(a.registrations));
  }
}

int runRegisterWalkCommand(const Arguments& args, const RegisterRequest& request) {
  WalkTrackingOptions walk;
  walk.reregister = !args.isSet("single");
  const RegisterWalkOutcome outcome =
      runRegisterWalk(request, walk, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, outcome.summary, [&] { printWalk(outcome); });
}

int runRegisterCommand(const Arguments& args) {
  RegisterRequest request;
  request.packPath = args.text("pack");
  request.sessionFolder = args.text("session");
  request.workspace = args.text("workspace");
  request.near = args.text("near");
  request.threads = args.integer("threads");
  readEngineOptions(args, request.options, request.fusion);
  readExpectedPose(args, request.options);
  request.recordToLog = args.isSet("record");
  request.walkAsWalked = args.isSet("as-walked");
  if (args.isSet("walk")) return runRegisterWalkCommand(args, request);
  const RegisterOutcome outcome = runRegister(request, consoleProgress(args.isSet("quiet")));
  for (const std::string& w : outcome.recordingWarnings)
    std::fprintf(stderr, "plumb: warning: %s\n", w.c_str());
  return printOutcome(args, outcome.summary, [&] { printResult(outcome); });
}

}  // namespace

Command registerCommand() {
  CommandSpec spec{
      "register",
      "Find the room and pose of a recorded sweep in a pack.",
      {},
      std::vector<OptionSpec>{
          packOption(), sessionOption(), workspaceOption(), nearOption(),
          jsonFlag("Print the result as JSON."), threadsOption(),
          flag({"record"},
               "Append the attempt to the session's log, as the headset app does (with --walk: "
               "every registration along the walk, accepted or not)."),
          flag({"walk"},
               "The session is a walk through many rooms: register at its start, then again "
               "every few metres, on entering a room and after tracking broke, near the pose "
               "the walk has; print every registration and the rooms visited."),
          flag({"single"},
               "With --walk: the baseline, one registration at the start and then tracking "
               "alone."),
          flag({"as-walked"},
               "With --walk: feed the frames one by one as the headset does (the engine keeps "
               "the last seconds' images and learns the frame rate), instead of reading each "
               "window again from the recording."),
          quietFlag()} +
          expectedPoseOptions() + engineOptions()};
  return {spec, runRegisterCommand};
}

}  // namespace plumb::cli
