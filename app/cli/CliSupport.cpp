#include "cli/CliSupport.h"

#include <unistd.h>
#include <QJsonDocument>
#include <csignal>
#include <cstdio>
#include <mutex>

#include "core/ErrorText.h"
#include "device/DeviceError.h"

namespace plumb::cli {
namespace {

std::atomic<bool> gCancel{false};

extern "C" void onInterrupt(int /*signal*/) {
  gCancel.store(true);
}

}  // namespace

bool parseArguments(QCommandLineParser& parser, const QStringList& arguments,
                    const QString& description, int& exitCode) {
  parser.setApplicationDescription(description);
  const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                QStringLiteral("Show this help."));
  parser.addOption(help);
  if (!parser.parse(arguments)) {
    std::fprintf(stderr, "plumb: %s\n\n%s", qPrintable(parser.errorText()),
                 qPrintable(parser.helpText()));
    exitCode = kExitUsage;
    return false;
  }
  if (parser.isSet(help)) {
    std::printf("%s", qPrintable(parser.helpText()));
    exitCode = kExitOk;
    return false;
  }
  return true;
}

Progress consoleProgress(bool quiet) {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  Progress progress;
  progress.cancel = &gCancel;
  if (quiet) return progress;
  const bool terminal = isatty(fileno(stderr)) != 0;
  auto lastStage = std::make_shared<std::string>();
  auto lastPercent = std::make_shared<int>(-1);
  progress.report = [terminal, lastStage, lastPercent](const std::string& stage, double fraction) {
    const int percent = int(fraction * 100.0 + 0.5);
    if (terminal) {
      if (stage == *lastStage && percent == *lastPercent) return;
      const int filled = percent / 5;
      std::fprintf(stderr, "\r%-32s [%-20s] %3d%%", stage.c_str(),
                   std::string(std::size_t(filled), '#').c_str(), percent);
      if (percent >= 100) std::fprintf(stderr, "\n");
    } else if (stage != *lastStage) {
      std::fprintf(stderr, "plumb: %s...\n", stage.c_str());
    }
    std::fflush(stderr);
    *lastStage = stage;
    *lastPercent = percent;
  };
  return progress;
}

int runGuarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& error) {
    std::fprintf(stderr, "\nplumb: %s\n", qPrintable(userMessage(error)));
    return error.code() == ErrorCode::Cancelled ? kExitCancelled : kExitFailed;
  } catch (const device::DeviceError& error) {
    std::fprintf(stderr, "\nplumb: %s\n", qPrintable(error.message()));
    return error.kind() == device::DeviceError::Kind::Cancelled ? kExitCancelled : kExitFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "\nplumb: out of memory\n");
    return kExitFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nplumb: unexpected error: %s\n", e.what());
    return kExitFailed;
  }
}

void printJson(const QJsonObject& object) {
  std::printf("%s\n", QJsonDocument(object).toJson(QJsonDocument::Indented).constData());
}

void printLine(const QString& text) {
  std::printf("%s\n", qPrintable(text));
}

double numberOption(const QCommandLineParser& parser, const QString& name) {
  bool ok = false;
  const double value = parser.value(name).toDouble(&ok);
  if (!ok)
    throw Error(ErrorCode::InvalidArgument, {},
                "--" + name.toStdString() + " expects a number, not '" +
                    parser.value(name).toStdString() + "'");
  return value;
}

QList<QCommandLineOption> engineOptions() {
  const RegistrationOptions defaults;
  return {
      {QStringLiteral("seed"), QStringLiteral("RANSAC seed."), QStringLiteral("S"),
       QString::number(defaults.seed)},
      {QStringLiteral("coarse-iterations"),
       QStringLiteral("RANSAC iterations per workspace, coarse stage."), QStringLiteral("N"),
       QString::number(defaults.coarseIterations)},
      {QStringLiteral("fine-iterations"),
       QStringLiteral("RANSAC iterations per candidate, precision stage."), QStringLiteral("N"),
       QString::number(defaults.fineIterations)},
      {QStringLiteral("candidates"), QStringLiteral("Workspaces passed to the precision stage."),
       QStringLiteral("N"), QString::number(defaults.fineCandidates)},
      {QStringLiteral("max-range"), QStringLiteral("Range gate of the fusion (m)."),
       QStringLiteral("M"), QString::number(double(FusionOptions{}.maxRangeM))},
      {QStringLiteral("edge-tau"),
       QStringLiteral("Surface variation threshold of the edge-aware decimation."),
       QStringLiteral("TAU"), QString::number(double(defaults.edgeTau))}};
}

void readEngineOptions(const QCommandLineParser& parser, RegistrationOptions& options,
                       FusionOptions& fusion) {
  options.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
  options.coarseIterations = int(numberOption(parser, QStringLiteral("coarse-iterations")));
  options.fineIterations = int(numberOption(parser, QStringLiteral("fine-iterations")));
  options.fineCandidates = int(numberOption(parser, QStringLiteral("candidates")));
  options.edgeTau = float(numberOption(parser, QStringLiteral("edge-tau")));
  fusion.maxRangeM = float(numberOption(parser, QStringLiteral("max-range")));
}

}  // namespace plumb::cli
