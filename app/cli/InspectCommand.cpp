#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/Registration.h"

namespace plumb::cli {
namespace {

/// The motion's turn about the vertical (degrees) and its horizontal shift (metres).
std::pair<double, double> turnAndShift(const Eigen::Matrix4f& m) {
  const double turn = std::atan2(double(m(1, 0)), double(m(0, 0))) * 180.0 / M_PI;
  return {turn, double(m.topRightCorner<2, 1>().norm())};
}

QJsonArray twinsJson(const Pack& pack, const std::vector<TwinPair>& twins) {
  QJsonArray out;
  for (const TwinPair& t : twins) {
    const auto [turn, shift] = turnAndShift(t.bFromA);
    out.append(QJsonObject{
        {"workspaces", QJsonArray{t.a, t.b}},
        {"names", QJsonArray{QString::fromStdString(pack.workspaces[std::size_t(t.a)].name),
                             QString::fromStdString(pack.workspaces[std::size_t(t.b)].name)}},
        {"fitness", t.fitness},
        {"turnDeg", turn},
        {"shiftM", shift}});
  }
  return out;
}

void printPack(const QString& path, const Pack& pack, const std::vector<TwinPair>& twins) {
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
  printLine(QStringLiteral("Twin rooms (a scan of one fits the other): %1").arg(twins.size()));
  for (const TwinPair& t : twins) {
    const auto [turn, shift] = turnAndShift(t.bFromA);
    printLine(QStringLiteral("  %1 and %2: shells %3 on each other, turned %4 deg, %5 m apart")
                  .arg(QString::fromStdString(pack.workspaces[std::size_t(t.a)].name),
                       QString::fromStdString(pack.workspaces[std::size_t(t.b)].name))
                  .arg(t.fitness, 0, 'f', 2)
                  .arg(turn, 0, 'f', 0)
                  .arg(shift, 0, 'f', 1));
  }
}

int runInspectCommand(const Arguments& args) {
  const QString path = args.positional(0);
  const Pack pack = readPackFile(path.toStdString());  // verifies the hash
  const RegistrationOptions defaults;
  const RegistrationModel model(pack, defaults);  // finds the twins
  const QJsonObject summary{
      {"twins", twinsJson(pack, model.twins())},
      {"path", path},
      {"verified", true},
      {"contentSha256", QString::fromStdString(pack.contentSha256)},
      {"manifest", QJsonDocument::fromJson(QByteArray::fromStdString(pack.manifestJson)).object()}};
  return printOutcome(args, summary, [&] { printPack(path, pack, model.twins()); });
}

}  // namespace

Command inspectCommand() {
  CommandSpec spec{"inspect",
                   "Print a pack's manifest, verify its content hash, and list its twin rooms.",
                   {{"PACK", "Pack file."}},
                   {jsonFlag("Print the manifest as JSON, with the verification.")}};
  return {spec, runInspectCommand};
}

}  // namespace plumb::cli
