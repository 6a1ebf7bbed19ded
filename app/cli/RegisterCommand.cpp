#include <QJsonObject>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/RegisterJob.h"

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
          flag({"record"}, "Append the attempt to the session's log, as the headset app does."),
          quietFlag()} +
          expectedPoseOptions() + engineOptions()};
  return {spec, runRegisterCommand};
}

}  // namespace plumb::cli
