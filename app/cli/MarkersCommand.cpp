#include <QJsonArray>
#include <QJsonObject>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/PackMarkers.h"
#include "headset/pack/PackReader.h"
#include "report/MarkerSheet.h"

namespace plumb::cli {
namespace {

const PositionalSpec kPack{"PACK", "The pack."};

void printMarkers(const Pack& pack) {
  if (pack.markers.empty()) printLine(QStringLiteral("No markers."));
  for (const QJsonValue& v : markersJson(pack)) {
    const QJsonObject m = v.toObject();
    const QJsonArray c = m.value(QStringLiteral("centre")).toArray();
    const QJsonObject e = m.value(QStringLiteral("element")).toObject();
    printLine(QStringLiteral("%1  %2 mm  at %3, %4, %5  on %6 %7 (%8)  in %9")
                  .arg(m.value(QStringLiteral("id")).toString(), -6)
                  .arg(m.value(QStringLiteral("sizeM")).toDouble() * 1000, 0, 'f', 0)
                  .arg(c[0].toDouble(), 0, 'f', 3)
                  .arg(c[1].toDouble(), 0, 'f', 3)
                  .arg(c[2].toDouble(), 0, 'f', 3)
                  .arg(e.value(QStringLiteral("type")).toString(),
                       e.value(QStringLiteral("name")).toString(),
                       e.value(QStringLiteral("globalId")).toString(),
                       m.value(QStringLiteral("room")).toString()));
    if (m.contains(QStringLiteral("advice")))
      printLine(QStringLiteral("        note: ") + m.value(QStringLiteral("advice")).toString());
  }
}

// Writes `markers` into the pack and prints what it holds now.
int rewrite(const Arguments& args, const std::vector<PackMarker>& markers) {
  const QString packPath = args.positional(0);
  const std::string hash = rewritePackMarkers(packPath, markers);
  const Pack written = readPackFile(packPath.toStdString());
  const QJsonObject summary{{"pack", packPath},
                            {"contentSha256", QString::fromStdString(hash)},
                            {"markers", markersJson(written)}};
  return printOutcome(args, summary, [&] {
    printMarkers(written);
    printLine(QStringLiteral("Pack %1 rewritten (SHA-256 %2).")
                  .arg(packPath, QString::fromStdString(hash).left(16)));
  });
}

Pack readPack(const Arguments& args) {
  return readPackFile(args.positional(0).toStdString());
}

int runAdd(const Arguments& args) {
  MarkerRequest request;
  if (!args.isSet("auto")) {
    const std::vector<double> at = args.numbers("at", 3);
    request.atBim = Vec3d(at[0], at[1], at[2]);
  }
  const Pack pack = readPack(args);
  std::vector<PackMarker> markers = pack.markers;
  if (args.isSet("auto")) {
    AutoMarkerOptions options;
    options.count = args.integer("auto");
    options.sizeM = args.number("size");
    options.heightM = args.number("height");
    const std::vector<PackMarker> added = placeMarkersAutomatically(pack, options);
    markers.insert(markers.end(), added.begin(), added.end());
  } else {
    request.id = args.text("id").toStdString();
    request.elementGlobalId = args.text("element").toStdString();
    request.sizeM = args.number("size");
    markers.push_back(placeMarker(pack, request));
  }
  return rewrite(args, markers);
}

int runList(const Arguments& args) {
  const Pack pack = readPack(args);
  return printOutcome(args,
                      QJsonObject{{"pack", args.positional(0)}, {"markers", markersJson(pack)}},
                      [&] { printMarkers(pack); });
}

int runRemove(const Arguments& args) {
  std::vector<PackMarker> markers = readPack(args).markers;
  const std::string id = args.text("id").toStdString();
  const auto before = markers.size();
  markers.erase(std::remove_if(markers.begin(), markers.end(),
                               [&](const PackMarker& m) { return m.id == id; }),
                markers.end());
  if (markers.size() == before)
    throw Error(ErrorCode::InvalidArgument, args.positional(0).toStdString(),
                "no marker '" + id + "' in the pack");
  return rewrite(args, markers);
}

int runSheet(const Arguments& args) {
  const Pack pack = readPack(args);
  writeMarkerSheet(args.text("output").toStdString(), pack);
  printLine(
      QStringLiteral("Wrote %1 page(s) to %2.").arg(pack.markers.size()).arg(args.text("output")));
  return kExitOk;
}

}  // namespace

Command markersAddCommand() {
  CommandSpec spec{
      "markers add",
      "Place a QR marker on an element of the model (in the pack), or N of them on flat walls.",
      {kPack},
      {text({"element"}, "GUID", "The GlobalId of the element it goes on."),
       text({"at"}, "X,Y,Z", "Near the code's centre, BIM frame, metres."),
       text({"id"}, "ID", "The marker's id (what it encodes)."),
       number({"size"}, "M", "Printed side in metres (at least 0.05; 0.10 to 0.25 recommended).",
              "0.15"),
       integer({"auto"}, "N", "Place N markers on flat walls spread over the workspaces."),
       number({"height"}, "M", "With --auto: centre height above the floor.", "1.5"), jsonFlag()},
      {{"element", "at", "id"}, {"auto"}}};
  return {spec, runAdd};
}

Command markersListCommand() {
  return {{"markers list", "The pack's QR markers.", {kPack}, {jsonFlag()}}, runList};
}

Command markersRemoveCommand() {
  CommandSpec spec{"markers remove",
                   "Remove a QR marker from the pack.",
                   {kPack},
                   {text({"id"}, "ID", "The marker's id.").require(), jsonFlag()}};
  return {spec, runRemove};
}

Command markersSheetCommand() {
  CommandSpec spec{"markers sheet",
                   "Print the pack's QR markers, one per page, to place on site.",
                   {kPack},
                   {outputOption("FILE.pdf", "The PDF to write."), jsonFlag()}};
  return {spec, runSheet};
}

}  // namespace plumb::cli
