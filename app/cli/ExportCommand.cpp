#include <QCommandLineParser>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "desktop/export/PlyExport.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {

int exportCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("pack"), QStringLiteral("Pack file."));
  const QCommandLineOption ply(QStringLiteral("ply"),
                               QStringLiteral("Folder for one PLY per workspace and level."),
                               QStringLiteral("DIR"));
  parser.addOption(ply);
  int exitCode = 0;
  if (!parseArguments(parser, arguments, QStringLiteral("Export a pack's point clouds."), exitCode))
    return exitCode;
  return runGuarded([&] {
    if (parser.positionalArguments().size() != 1 || !parser.isSet(ply))
      throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb export PACK --ply DIR");
    const Pack pack = readPackFile(parser.positionalArguments()[0].toStdString());
    const std::vector<std::string> files = exportPackPly(pack, parser.value(ply).toStdString());
    printLine(QStringLiteral("Wrote %1 PLY files to %2").arg(files.size()).arg(parser.value(ply)));
    return kExitOk;
  });
}

}  // namespace plumb::cli
