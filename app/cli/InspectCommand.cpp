#include <QJsonDocument>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "headset/pack/PackReader.h"

namespace plumb::cli {
namespace {

void printPack(const QString& path, const Pack& pack) {
  printLine(QStringLiteral("Pack %1: format version %2, content SHA-256 %3 (verified)")
                .arg(path)
                .arg(pack.formatVersion)
                .arg(QString::fromStdString(pack.contentSha256)));
  printLine(QStringLiteral("Created by %1 at %2 from %3 (sha256 %4)")
                .arg(QString::fromStdString(pack.createdBy), QString::fromStdString(pack.createdAt),
                     QString::fromStdString(pack.sourceName),
                     QString::fromStdString(pack.sourceSha256).left(16)));
  printLine(QStringLiteral("Origin (BIM frame, m): %1 %2 %3")
                .arg(pack.origin.x(), 0, 'f', 3)
                .arg(pack.origin.y(), 0, 'f', 3)
                .arg(pack.origin.z(), 0, 'f', 3));
  const PackParameters& p = pack.parameters;
  printLine(
      QStringLiteral("Parameters: grid %1 m, probe %2 m, %3 rays, base/fine/coarse %4/%5/%6 m, "
                     "FPFH radius %7 x voxel")
          .arg(p.gridM)
          .arg(p.probeM)
          .arg(p.rays)
          .arg(p.baseM)
          .arg(p.fineM)
          .arg(p.coarseM)
          .arg(p.fpfhRadiusFactor));
  printLine(QStringLiteral("%1 elements, %2 workspaces:")
                .arg(pack.elements.size())
                .arg(pack.workspaces.size()));
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& ws = pack.workspaces[w];
    printLine(QStringLiteral("  %1  %2  probes %3  points %4/%5/%6")
                  .arg(w, 3)
                  .arg(QString::fromStdString(ws.name), -28)
                  .arg(ws.probes.size(), 5)
                  .arg(ws.level(PackLevelId::Base).points.size())
                  .arg(ws.level(PackLevelId::Fine).points.size())
                  .arg(ws.level(PackLevelId::Coarse).points.size()));
  }
}

int runInspectCommand(const Arguments& args) {
  const QString path = args.positional(0);
  const Pack pack = readPackFile(path.toStdString());  // verifies the hash
  const QJsonObject summary{
      {"path", path},
      {"verified", true},
      {"contentSha256", QString::fromStdString(pack.contentSha256)},
      {"manifest", QJsonDocument::fromJson(QByteArray::fromStdString(pack.manifestJson)).object()}};
  return printOutcome(args, summary, [&] { printPack(path, pack); });
}

}  // namespace

Command inspectCommand() {
  CommandSpec spec{"inspect",
                   "Print a pack's manifest and verify its content hash.",
                   {{"PACK", "Pack file."}},
                   {jsonFlag("Print the manifest as JSON, with the verification.")}};
  return {spec, runInspectCommand};
}

}  // namespace plumb::cli
