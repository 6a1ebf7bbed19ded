#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/ReviewJob.h"
#include "headset/common/AtomicFile.h"

namespace plumb::cli {

int reviewCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  const QCommandLineOption model(QStringLiteral("model"), QStringLiteral("The building model."),
                                 QStringLiteral("MODEL"));
  const QCommandLineOption pack(QStringLiteral("pack"), QStringLiteral("Pack of the site."),
                                QStringLiteral("PACK"));
  const QCommandLineOption session(QStringLiteral("session"),
                                   QStringLiteral("StreamRecorder recording folder."),
                                   QStringLiteral("DIR"));
  const QCommandLineOption csv(QStringLiteral("csv"),
                               QStringLiteral("Write one row per observed element to F."),
                               QStringLiteral("F"));
  const QCommandLineOption ply(QStringLiteral("ply"),
                               QStringLiteral("Write the deviation points to F (PLY, float "
                                              "property 'deviation' in metres)."),
                               QStringLiteral("F"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({model, pack, session, csv, ply, json, quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Register a session and compare it with the model, element "
                                     "by element."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    if (!parser.isSet(model) || !parser.isSet(pack) || !parser.isSet(session))
      throw Error(ErrorCode::InvalidArgument, {},
                  "usage: plumb review --model MODEL --pack PACK --session DIR");
    ReviewRequest request;
    request.modelPath = parser.value(model);
    request.registration.packPath = parser.value(pack);
    request.registration.sessionFolder = parser.value(session);
    if (parser.isSet(ply)) request.plyPath = parser.value(ply);
    const ReviewOutcome outcome = runReview(request, consoleProgress(parser.isSet(quiet)));
    if (parser.isSet(csv))
      writeFileAtomically(parser.value(csv).toStdString(),
                          elementReviewCsv(outcome.model, outcome.elements));
    if (parser.isSet(json)) {
      printJson(outcome.summary);
      return kExitOk;
    }
    const QJsonObject byStatus = outcome.summary.value(QStringLiteral("byStatus")).toObject();
    for (auto it = byStatus.begin(); it != byStatus.end(); ++it)
      printLine(QStringLiteral("%1: %2").arg(it.key()).arg(it.value().toInt()));
    for (std::size_t e = 0; e < outcome.elements.size(); ++e) {
      const ElementReview& r = outcome.elements[e];
      if (r.status != ElementStatus::OutOfTolerance && r.status != ElementStatus::Missing) continue;
      const ModelElement& m = outcome.model.elements[e];
      printLine(QStringLiteral("  %1 %2 (%3): %4, %5 mm")
                    .arg(QString::fromStdString(m.type), QString::fromStdString(m.name),
                         QString::fromStdString(m.globalId),
                         QString::fromLatin1(elementStatusName(r.status)))
                    .arg(r.medianSignedM * 1000, 0, 'f', 1));
    }
    return kExitOk;
  });
}

}  // namespace plumb::cli
