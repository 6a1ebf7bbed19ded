#pragma once
// A `plumb` command: its table and what it does with the arguments read against it. One rule
// for the exit code of every command: 0 done, 1 a usage error (the command line is wrong), 2
// failed, 130 cancelled.

#include <QStringList>
#include <functional>
#include <vector>

#include "cli/Arguments.h"
#include "cli/CommandSpec.h"

namespace plumb::cli {

struct Command {
  CommandSpec spec;
  std::function<int(const Arguments&)> run;
};

/// Reads `arguments` (those after the command's name) against the command's table, then prints
/// its help, or a usage error, or runs it, turning errors into messages and exit codes.
int runCommand(const Command& command, const QStringList& arguments);

/// "plumb prepare: missing -o/--output PACK", the usage line, and where to find the options.
void printUsageError(const CommandSpec& spec, const QString& message);

}  // namespace plumb::cli
