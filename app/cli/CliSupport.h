#pragma once
// What every `plumb` subcommand shares: argument parsing, progress on stderr, Ctrl-C
// cancellation, error printing, and JSON output.

#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>
#include <atomic>
#include <functional>

#include "headset/capture/ScanFusion.h"
#include "headset/common/Progress.h"
#include "headset/registration/Registration.h"

namespace plumb::cli {

/// Exit codes: 0 success, 1 bad usage, 2 failed, 130 cancelled (as shells do for SIGINT).
constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitFailed = 2;
constexpr int kExitCancelled = 130;

/// Parses `arguments` (starting with the subcommand name); prints usage and returns false on
/// error or --help (setting `exitCode`).
bool parseArguments(QCommandLineParser& parser, const QStringList& arguments,
                    const QString& description, int& exitCode);

/// A progress sink that draws a one-line bar on stderr (when it is a terminal, otherwise a
/// line per stage) and is cancelled by Ctrl-C.
Progress consoleProgress(bool quiet);

/// Runs `body`, turning plumb::Error into a message on stderr and an exit code.
int runGuarded(const std::function<int()>& body);

void printJson(const QJsonObject& object);
void printLine(const QString& text);

/// Reads a double/int option, failing with a clear message when it is not a number.
double numberOption(const QCommandLineParser& parser, const QString& name);

/// The registration engine's options that `register` and `session replay` share: --seed,
/// --coarse-iterations, --fine-iterations, --candidates, --max-range, --edge-tau.
QList<QCommandLineOption> engineOptions();
/// Reads them (defaults where not given) into `options` and `fusion`.
void readEngineOptions(const QCommandLineParser& parser, RegistrationOptions& options,
                       FusionOptions& fusion);

}  // namespace plumb::cli
