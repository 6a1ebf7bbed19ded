#pragma once
// The `plumb` subcommands. Each takes its arguments with the subcommand name first and
// returns the process exit code.

#include <QStringList>

namespace plumb::cli {

int synthCommand(const QStringList& arguments);
int prepareCommand(const QStringList& arguments);
int inspectCommand(const QStringList& arguments);
int exportCommand(const QStringList& arguments);
int demoCommand(const QStringList& arguments);
int simulateCommand(const QStringList& arguments);
int registerCommand(const QStringList& arguments);
int reviewCommand(const QStringList& arguments);
int sessionCommand(const QStringList& arguments);
int benchCommand(const QStringList& arguments);
int deviceCommand(const QStringList& arguments);
int pushCommand(const QStringList& arguments);
int sessionsCommand(const QStringList& arguments);
int pullCommand(const QStringList& arguments);
int recordCommand(const QStringList& arguments);
int markersCommand(const QStringList& arguments);

}  // namespace plumb::cli
