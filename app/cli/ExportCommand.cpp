#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "desktop/export/PlyExport.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {
namespace {

int runExportCommand(const Arguments& args) {
  const Pack pack = readPackFile(args.positional(0).toStdString());
  const QString folder = args.text("ply");
  const std::vector<std::string> files = exportPackPly(pack, folder.toStdString());
  printLine(QStringLiteral("Wrote %1 PLY files to %2").arg(files.size()).arg(folder));
  return kExitOk;
}

}  // namespace

Command exportCommand() {
  CommandSpec spec{"export",
                   "Write a pack's point clouds as PLY files.",
                   {{"PACK", "Pack file."}},
                   {path({"ply"}, "DIR", "Folder for one PLY per workspace and level.").require()}};
  return {spec, runExportCommand};
}

}  // namespace plumb::cli
