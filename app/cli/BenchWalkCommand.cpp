#include <QCoreApplication>
#include <QDir>
#include <QJsonObject>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/WalkBench.h"
#include "headset/common/AtomicFile.h"

namespace plumb::cli {
namespace {

void printWalkTable(const QJsonObject& methods) {
  std::printf("%-8s %6s %7s %8s %9s %9s %9s %9s %9s %6s %8s %7s %8s\n", "method", "walks", "rooms",
              "no pose", "med t cm", "p95 t cm", "med r deg", "rev med", "rev p95", "wrong",
              "med ms", "RSS MB", "ms ratio");
  const double plumbMs = methods.value(QStringLiteral("plumb"))
                             .toObject()
                             .value(QStringLiteral("median_reregister_ms"))
                             .toDouble();
  for (const char* name : {"plumb", "single"}) {
    const QJsonObject m = methods.value(QLatin1String(name)).toObject();
    const auto v = [&](const char* key) { return m.value(QLatin1String(key)).toDouble(); };
    std::printf(
        "%-8s %6.0f %7.0f %8.0f %9.2f %9.2f %9.3f %9.2f %9.2f %6.0f %8.0f %7.0f %7.1fx\n", name,
        v("walks"), v("rooms_entered"), v("rooms_without_pose"), 100 * v("median_room_t_err_m"),
        100 * v("p95_room_t_err_m"), v("median_room_r_err_deg"), 100 * v("median_review_t_err_m"),
        100 * v("p95_review_t_err_m"), v("wrong_reregistrations"), v("median_reregister_ms"),
        v("peak_rss_mb"), plumbMs > 0 ? v("median_reregister_ms") / plumbMs : 0.0);
  }
  const QJsonObject plumb = methods.value(QStringLiteral("plumb")).toObject();
  if (plumb.contains(QStringLiteral("review_elements")))
    std::printf(
        "review: %d of %d elements with the verdict of a review from the true poses "
        "(%.1f %%; %.1f %% unrefined); refined poses %.2f cm median, %.2f cm p95\n",
        plumb.value(QStringLiteral("review_same_verdicts")).toInt(),
        plumb.value(QStringLiteral("review_elements")).toInt(),
        100 * plumb.value(QStringLiteral("review_same_share")).toDouble(),
        100 * plumb.value(QStringLiteral("unrefined_review_same_share")).toDouble(),
        100 * plumb.value(QStringLiteral("median_refined_t_err_m")).toDouble(),
        100 * plumb.value(QStringLiteral("p95_refined_t_err_m")).toDouble());
}

int runBenchWalkCommand(const Arguments& args) {
  WalkBenchRequest request;
  request.packPath = args.text("pack");
  request.modelPath = args.text("model");
  request.walks = args.integer("walks");
  request.seed = args.count("seed");
  request.lengthM = args.number("walk-length");
  request.rooms = args.integer("walk-rooms");
  request.frameRateHz = args.number("walk-fps");
  request.asBuilt = args.text("as-built") == QLatin1String("mixed");
  request.workFolder = args.text("work");
  request.memoryWalks = args.integer("memory-walks");
  request.keepWalks = args.isSet("keep-walks");
  request.review = args.isSet("review");
  request.plumbExecutable = QCoreApplication::applicationFilePath();
  const WalkBenchOutcome outcome = runWalkBench(request, consoleProgress(args.isSet("quiet")));
  if (args.isSet("csv")) writeFileAtomically(args.text("csv").toStdString(), outcome.csv());
  const QJsonObject json = outcome.json();
  return printOutcome(args, json,
                      [&] { printWalkTable(json.value(QStringLiteral("methods")).toObject()); });
}

}  // namespace

Command benchWalkCommand() {
  CommandSpec spec{
      "bench walk",
      "Benchmark registration along simulated walkthroughs against one registration at the "
      "start.",
      {},
      {packOption(), modelOption("Model the pack was made from (the simulated as-built)."),
       integer({"walks"}, "N", "Number of walks.", "20"),
       integer({"seed"}, "S", "Seed of the first walk (walk k has seed S + k).", "1"),
       number({"walk-length"}, "METRES", "Each walk's least length.", "50"),
       integer({"walk-rooms"}, "N", "The least number of rooms each walk enters.", "8"),
       number({"walk-fps"}, "HZ", "Depth frames a second (1 to 5).", "5"),
       text({"as-built"}, "MIX",
            "The sites: none (as designed) or mixed (in every room entered a wall built "
            "1.5-10 cm off, now and then an element missing, clutter and people).",
            "mixed")
           .oneOf({"none", "mixed"}),
       integer({"memory-walks"}, "N",
               "Walks also registered by 'plumb register --walk' in its own process, for its "
               "memory.",
               "1"),
       path({"work"}, "DIR", "Folder for the walks' recordings (each removed after its walk).",
            QDir::temp().filePath(QStringLiteral("plumb-bench-walk"))),
       flag({"keep-walks"}, "Keep the walks' recordings in the work folder."),
       flag({"review"},
            "Also review each walk, each frame in its own pose (refined, and as the walk "
            "registered it), and compare its verdicts with a review from the true poses."),
       path({"csv"}, "FILE", "Also write one row per walk and method to FILE."), jsonFlag(),
       quietFlag()}};
  return {spec, runBenchWalkCommand};
}

}  // namespace plumb::cli
