#include "cli/CommonOptions.h"

#include "cli/CliSupport.h"
#include "core/PoseFile.h"

namespace plumb::cli {

OptionSpec jsonFlag(const QString& help) {
  return flag({QStringLiteral("json")}, help);
}

int printOutcome(const Arguments& args, const QJsonObject& json,
                 const std::function<void()>& printText) {
  if (args.isSet("json"))
    printJson(json);
  else
    printText();
  return kExitOk;
}

OptionSpec quietFlag() {
  return flag({QStringLiteral("q"), QStringLiteral("quiet")},
              QStringLiteral("No progress output."));
}

OptionSpec threadsOption() {
  return integer({QStringLiteral("threads")}, QStringLiteral("N"),
                 QStringLiteral("Worker threads (0: all cores)."), QStringLiteral("0"));
}

OptionSpec outputOption(const QString& valueName, const QString& help) {
  return path({QStringLiteral("o"), QStringLiteral("output")}, valueName, help).require();
}

OptionSpec deviceOption() {
  return text({QStringLiteral("device")}, QStringLiteral("NAME"),
              QStringLiteral("The device (see plumb device list)."))
      .require();
}

OptionSpec packOption(const QString& help) {
  return path({QStringLiteral("pack")}, QStringLiteral("PACK"), help).require();
}

OptionSpec modelOption(const QString& help) {
  return path({QStringLiteral("model")}, QStringLiteral("MODEL"), help).require();
}

OptionSpec workspaceOption() {
  return text({"workspace"}, "WORKSPACE",
              "Search this workspace only: its index (as 'plumb simulate --room' takes) or its "
              "name as the pack lists it. For a room the user knows, or one with a twin.");
}

OptionSpec nearOption() {
  return text({"near"}, "WORKSPACE",
              "The room you are near (an index or a name as the pack lists it): when the room "
              "has a twin, register in this one.");
}

std::vector<OptionSpec> expectedPoseOptions() {
  const PosePrior defaults;
  return {path({"expected-pose"}, "FILE",
               "The pose you expect (a file with \"T_bim_from_world\", as 'plumb register "
               "--json' and truth.json write it): search only near it, within --expected-radius "
               "and --expected-heading, with no kidnapped search."),
          number({"expected-radius"}, "M",
                 "How far from the expected pose's place the headset may be (m).",
                 QString::number(double(defaults.radiusM))),
          number({"expected-heading"}, "DEG",
                 "How far from the expected pose's heading the headset may be turned (degrees).",
                 QString::number(double(defaults.headingDeg)))};
}

void readExpectedPose(const Arguments& args, RegistrationOptions& options) {
  if (!args.isSet("expected-pose")) return;
  PosePrior prior;
  prior.T_bim_from_world = readPoseFile(args.text("expected-pose"));
  prior.radiusM = float(args.number("expected-radius"));
  prior.headingDeg = float(args.number("expected-heading"));
  options.prior.pose = prior;
}

OptionSpec sessionOption() {
  return path({QStringLiteral("session")}, QStringLiteral("DIR"),
              QStringLiteral("StreamRecorder recording folder."))
      .require();
}

std::vector<OptionSpec> ransacOptions() {
  const RegistrationOptions defaults;
  return {integer({QStringLiteral("coarse-iterations")}, QStringLiteral("N"),
                  QStringLiteral("RANSAC iterations per workspace, coarse stage."),
                  QString::number(defaults.coarseIterations)),
          integer({QStringLiteral("fine-iterations")}, QStringLiteral("N"),
                  QStringLiteral("RANSAC iterations per candidate, precision stage."),
                  QString::number(defaults.fineIterations)),
          integer({QStringLiteral("candidates")}, QStringLiteral("N"),
                  QStringLiteral("Workspaces passed to the precision stage."),
                  QString::number(defaults.fineCandidates)),
          number({QStringLiteral("icp-robust-scale")}, QStringLiteral("M"),
                 QStringLiteral("Geman-McClure scale of the narrow ICP phases (m); 0: least "
                                "squares."),
                 QString::number(double(defaults.icpRobustScaleM))),
          integer({QStringLiteral("set-aside")}, QStringLiteral("N"),
                  QStringLiteral("Elements built off their design set aside at most while the "
                                 "winner is polished; 0: every surface pulls on the pose."),
                  QString::number(defaults.polishOutliers.maxElements)),
          integer({QStringLiteral("slides")}, QStringLiteral("N"),
                  QStringLiteral("Other places of a long room tried as alternatives to the "
                                 "leader's (a corridor alike along its length); 0: none."),
                  QString::number(defaults.maxSlides)),
          number({QStringLiteral("hidden-margin")}, QStringLiteral("M"),
                 QStringLiteral("A model surface with a scan point this much nearer on its sight "
                                "line is hidden (clutter, people) and not counted as unseen; 0: "
                                "every visible surface counts."),
                 QString::number(double(defaults.hiddenMarginM)))};
}

void readRansacOptions(const Arguments& args, RegistrationOptions& options) {
  options.coarseIterations = args.integer(QStringLiteral("coarse-iterations"));
  options.fineIterations = args.integer(QStringLiteral("fine-iterations"));
  options.fineCandidates = args.integer(QStringLiteral("candidates"));
  options.icpRobustScaleM = float(args.number(QStringLiteral("icp-robust-scale")));
  options.polishOutliers.maxElements = args.integer(QStringLiteral("set-aside"));
  options.maxSlides = args.integer(QStringLiteral("slides"));
  options.hiddenMarginM = float(args.number(QStringLiteral("hidden-margin")));
}

std::vector<OptionSpec> engineOptions() {
  const RegistrationOptions defaults;
  return std::vector<OptionSpec>{integer({QStringLiteral("seed")}, QStringLiteral("S"),
                                         QStringLiteral("RANSAC seed."),
                                         QString::number(defaults.seed))} +
         ransacOptions() +
         std::vector<OptionSpec>{
             number({QStringLiteral("max-range")}, QStringLiteral("M"),
                    QStringLiteral("Range gate of the fusion (m)."),
                    QString::number(double(FusionOptions{}.maxRangeM))),
             number({QStringLiteral("edge-tau")}, QStringLiteral("TAU"),
                    QStringLiteral("Surface variation threshold of the edge-aware decimation."),
                    QString::number(double(defaults.edgeTau)))};
}

void readEngineOptions(const Arguments& args, RegistrationOptions& options, FusionOptions& fusion) {
  options.seed = args.count(QStringLiteral("seed"));
  readRansacOptions(args, options);
  options.edgeTau = float(args.number(QStringLiteral("edge-tau")));
  fusion.maxRangeM = float(args.number(QStringLiteral("max-range")));
}

}  // namespace plumb::cli
