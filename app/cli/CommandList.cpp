#include <algorithm>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"

namespace plumb::cli {
namespace {

const Command* find(const QString& name) {
  for (const Command& c : allCommands())
    if (c.spec.name == name) return &c;
  return nullptr;
}

// The usage lines of the commands whose name starts with `prefix` ("session " for its actions),
// each with its summary.
QString commandList(const QString& prefix) {
  QString out;
  for (const Command& c : allCommands())
    if (c.spec.name.startsWith(prefix))
      out += helpRow(c.spec.usageLine().section(QLatin1Char(' '), 1), c.spec.summary);
  return out;
}

void printList(std::FILE* to, const QString& head, const QString& prefix) {
  std::fprintf(to, "%s\n%s\nRun 'plumb <command> --help' for a command's options.\n",
               qPrintable(head), qPrintable(commandList(prefix)));
}

// `plumb session ACTION ...`: the action is the first argument that names one (options may come
// before it); without one, the list of the group's actions.
int runGroup(const QString& group, QStringList arguments) {
  const QString prefix = group + QLatin1Char(' ');
  for (int i = 0; i < arguments.size(); ++i) {
    if (const Command* action = find(prefix + arguments[i])) {
      arguments.removeAt(i);
      return runCommand(*action, arguments);
    }
  }
  const QString head = QStringLiteral("Usage: plumb %1 ACTION ...\n\nActions:").arg(group);
  if (arguments.contains(QLatin1String("--help")) || arguments.contains(QLatin1String("-h"))) {
    printList(stdout, head, prefix);
    return kExitOk;
  }
  const auto word = std::find_if(arguments.begin(), arguments.end(),
                                 [](const QString& a) { return !a.startsWith(QLatin1Char('-')); });
  if (word == arguments.end())
    std::fprintf(stderr, "plumb %s: missing the action\n", qPrintable(group));
  else
    std::fprintf(stderr, "plumb %s: unknown action '%s'\n", qPrintable(group), qPrintable(*word));
  printList(stderr, head, prefix);
  return kExitUsage;
}

bool isGroup(const QString& name) {
  const QString prefix = name + QLatin1Char(' ');
  for (const Command& c : allCommands())
    if (c.spec.name.startsWith(prefix)) return true;
  return false;
}

}  // namespace

const std::vector<Command>& allCommands() {
  static const std::vector<Command> commands = {
      synthCommand(),          prepareCommand(),           inspectCommand(),
      exportCommand(),         simulateCommand(),          registerCommand(),
      reviewCommand(),         sessionInfoCommand(),       sessionReplayCommand(),
      sessionMarkersCommand(), benchRegistrationCommand(), benchWalkCommand(),
      deviceAddCommand(),      deviceListCommand(),        deviceRemoveCommand(),
      pushCommand(),           sessionsCommand(),          pullCommand(),
      recordCommand(),         markersAddCommand(),        markersListCommand(),
      markersRemoveCommand(),  markersSheetCommand(),      demoCommand(),
  };
  return commands;
}

int runPlumb(const QStringList& arguments) {
  const QString head = QStringLiteral("Usage: plumb <command> [options]\n\nCommands:");
  if (arguments.isEmpty()) {
    printList(stderr, head, {});
    return kExitUsage;
  }
  if (arguments[0] == QLatin1String("--help") || arguments[0] == QLatin1String("-h")) {
    printList(stdout, head, {});
    return kExitOk;
  }
  if (const Command* command = find(arguments[0])) return runCommand(*command, arguments.mid(1));
  if (isGroup(arguments[0])) return runGroup(arguments[0], arguments.mid(1));
  std::fprintf(stderr, "plumb: unknown command '%s'\n\n", qPrintable(arguments[0]));
  printList(stderr, head, {});
  return kExitUsage;
}

}  // namespace plumb::cli
