#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/PackMarkers.h"
#include "headset/pack/PackReader.h"
#include "report/MarkerSheet.h"

namespace plumb::cli {
namespace {

constexpr const char* kUsage =
    "usage: plumb markers add PACK --element GUID --at X,Y,Z --id ID [--size M]\n"
    "       plumb markers add PACK --auto N [--size M] [--height M]\n"
    "       plumb markers list PACK [--json]\n"
    "       plumb markers remove PACK --id ID\n"
    "       plumb markers sheet PACK -o FILE.pdf";

Vec3d pointOption(const QCommandLineParser& parser, const QString& name) {
  const QStringList parts = parser.value(name).split(QLatin1Char(','));
  bool ok = parts.size() == 3;
  Vec3d v = Vec3d::Zero();
  for (int k = 0; ok && k < 3; ++k) v[k] = parts[k].trimmed().toDouble(&ok);
  if (!ok)
    throw Error(ErrorCode::InvalidArgument, {},
                "--" + name.toStdString() + " takes three numbers: X,Y,Z (BIM frame, metres)");
  return v;
}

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

}  // namespace

int markersCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("add|list|remove|sheet"),
                               QStringLiteral("What to do with the pack's QR markers."));
  parser.addPositionalArgument(QStringLiteral("PACK"), QStringLiteral("The pack."));
  const QCommandLineOption element(QStringLiteral("element"),
                                   QStringLiteral("add: the GlobalId of the element it goes on."),
                                   QStringLiteral("GUID"));
  const QCommandLineOption at(QStringLiteral("at"),
                              QStringLiteral("add: near the code's centre, BIM frame, metres."),
                              QStringLiteral("X,Y,Z"));
  const QCommandLineOption id(QStringLiteral("id"),
                              QStringLiteral("add, remove: the marker's id (what it encodes)."),
                              QStringLiteral("ID"));
  const QCommandLineOption size(QStringLiteral("size"),
                                QStringLiteral("add: printed side in metres (at least 0.05; "
                                               "0.10 to 0.25 recommended)."),
                                QStringLiteral("M"), QStringLiteral("0.15"));
  const QCommandLineOption automatic(
      QStringLiteral("auto"),
      QStringLiteral("add: place N markers on flat walls spread over the workspaces."),
      QStringLiteral("N"));
  const QCommandLineOption height(QStringLiteral("height"),
                                  QStringLiteral("add --auto: centre height above the floor."),
                                  QStringLiteral("M"), QStringLiteral("1.5"));
  const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")},
                                  QStringLiteral("sheet: the PDF to write."),
                                  QStringLiteral("FILE"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({element, at, id, size, automatic, height, output, json});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Place QR markers on the model (in the pack) and print "
                                     "their sheet."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 2) throw Error(ErrorCode::InvalidArgument, {}, kUsage);
    const QString action = args[0], packPath = args[1];
    const Pack pack = readPackFile(packPath.toStdString());
    if (action == QLatin1String("list")) {
      if (parser.isSet(json))
        printJson(QJsonObject{{"pack", packPath}, {"markers", markersJson(pack)}});
      else
        printMarkers(pack);
      return kExitOk;
    }
    if (action == QLatin1String("sheet")) {
      if (!parser.isSet(output))
        throw Error(ErrorCode::InvalidArgument, {}, "markers sheet needs -o FILE.pdf");
      writeMarkerSheet(parser.value(output).toStdString(), pack);
      printLine(QStringLiteral("Wrote %1 page(s) to %2.")
                    .arg(pack.markers.size())
                    .arg(parser.value(output)));
      return kExitOk;
    }
    std::vector<PackMarker> markers = pack.markers;
    std::vector<PackMarker> added;
    if (action == QLatin1String("add") && parser.isSet(automatic)) {
      AutoMarkerOptions options;
      options.count = int(numberOption(parser, QStringLiteral("auto")));
      options.sizeM = numberOption(parser, QStringLiteral("size"));
      options.heightM = numberOption(parser, QStringLiteral("height"));
      added = placeMarkersAutomatically(pack, options);
    } else if (action == QLatin1String("add")) {
      if (!parser.isSet(element) || !parser.isSet(at) || !parser.isSet(id))
        throw Error(ErrorCode::InvalidArgument, {}, kUsage);
      MarkerRequest request;
      request.id = parser.value(id).toStdString();
      request.elementGlobalId = parser.value(element).toStdString();
      request.atBim = pointOption(parser, QStringLiteral("at"));
      request.sizeM = numberOption(parser, QStringLiteral("size"));
      added.push_back(placeMarker(pack, request));
    } else if (action == QLatin1String("remove")) {
      const auto before = markers.size();
      markers.erase(std::remove_if(markers.begin(), markers.end(),
                                   [&](const PackMarker& m) {
                                     return m.id == parser.value(id).toStdString();
                                   }),
                    markers.end());
      if (markers.size() == before)
        throw Error(ErrorCode::InvalidArgument, packPath.toStdString(),
                    "no marker '" + parser.value(id).toStdString() + "' in the pack");
    } else {
      throw Error(ErrorCode::InvalidArgument, {}, kUsage);
    }
    markers.insert(markers.end(), added.begin(), added.end());
    const std::string hash = rewritePackMarkers(packPath, markers);
    Pack written = readPackFile(packPath.toStdString());
    if (parser.isSet(json)) {
      printJson(QJsonObject{{"pack", packPath},
                            {"contentSha256", QString::fromStdString(hash)},
                            {"markers", markersJson(written)}});
    } else {
      printMarkers(written);
      printLine(QStringLiteral("Pack %1 rewritten (SHA-256 %2).")
                    .arg(packPath, QString::fromStdString(hash).left(16)));
    }
    return kExitOk;
  });
}

}  // namespace plumb::cli
