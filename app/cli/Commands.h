#pragma once
// The `plumb` commands, each its table and its body. An action of a command (`session replay`)
// is a command of its own, named by both words.

#include <QStringList>
#include <vector>

#include "cli/Command.h"

namespace plumb::cli {

Command synthCommand();
Command prepareCommand();
Command inspectCommand();
Command exportCommand();
Command simulateCommand();
Command registerCommand();
Command reviewCommand();
Command sessionInfoCommand();
Command sessionReplayCommand();
Command sessionMarkersCommand();
Command benchRegistrationCommand();
Command benchWalkCommand();
Command deviceAddCommand();
Command deviceListCommand();
Command deviceRemoveCommand();
Command pushCommand();
Command sessionsCommand();
Command pullCommand();
Command recordCommand();
Command markersAddCommand();
Command markersListCommand();
Command markersRemoveCommand();
Command markersSheetCommand();
Command demoCommand();

/// Every command, in the order `plumb --help` lists them.
const std::vector<Command>& allCommands();

/// `plumb` with `arguments` (those after the program's name): finds the command and runs it.
int runPlumb(const QStringList& arguments);

}  // namespace plumb::cli
