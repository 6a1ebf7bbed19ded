#pragma once
// What every `plumb` subcommand shares: exit codes, progress on stderr, Ctrl-C cancellation,
// error printing, and JSON output.

#include <QJsonObject>
#include <QString>
#include <functional>

#include "headset/common/Progress.h"

namespace plumb::cli {

/// Exit codes: 0 success, 1 bad usage, 2 failed, 130 cancelled (as shells do for SIGINT).
constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitFailed = 2;
constexpr int kExitCancelled = 130;

/// A progress sink that draws a one-line bar on stderr (when it is a terminal, otherwise a
/// line per stage) and is cancelled by Ctrl-C.
Progress consoleProgress(bool quiet);

/// Runs `body`, turning plumb::Error into a message on stderr and an exit code.
int runGuarded(const std::function<int()>& body);

void printJson(const QJsonObject& object);
void printLine(const QString& text);

}  // namespace plumb::cli
