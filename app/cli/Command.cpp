#include "cli/Command.h"

#include <cstdio>

#include "cli/CliSupport.h"

namespace plumb::cli {

int runCommand(const Command& command, const QStringList& arguments) {
  return runGuarded([&] {
    try {
      const Arguments args(command.spec, arguments);
      if (!args.helpRequested()) return command.run(args);
      std::printf("%s", qPrintable(command.spec.helpText()));
      return kExitOk;
    } catch (const UsageError& error) {
      printUsageError(command.spec, QString::fromStdString(error.what()));
      return kExitUsage;
    }
  });
}

void printUsageError(const CommandSpec& spec, const QString& message) {
  std::fprintf(stderr, "plumb %s: %s\nUsage: %s\nRun 'plumb %s --help' for its options.\n",
               qPrintable(spec.name), qPrintable(message), qPrintable(spec.usageLine()),
               qPrintable(spec.name));
}

}  // namespace plumb::cli
