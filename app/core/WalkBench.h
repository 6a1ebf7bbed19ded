#pragma once
// `plumb bench walk` as a function: simulated walkthroughs through a building, each registered
// along the way (method "plumb", WalkRegistration.h) and by the baseline that registers once at
// the start and then follows tracking alone (method "single"), judged against the simulator's
// every-frame truth where each room is entered (WalkJob.h). The engine's memory is measured in
// its own process (`plumb register --walk`), as on a headset.

#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <string>
#include <vector>

#include "core/WalkJob.h"
#include "headset/common/Progress.h"

namespace plumb {

struct WalkBenchRequest {
  QString modelPath;
  QString packPath;
  int walks = 20;
  std::uint64_t seed = 1;  ///< Walk k is simulated with seed + k.
  double lengthM = 50.0;
  int rooms = 8;
  double frameRateHz = 5.0;
  bool asBuilt = true;  ///< Sites that differ from their model in every room entered.
  WalkTrackingOptions tracking;
  QString workFolder;       ///< Where each walk's recording is written (and removed after).
  int memoryWalks = 1;      ///< Walks also registered in their own process, for memory.
  QString plumbExecutable;  ///< For the memory runs; empty: none.
  bool keepWalks = false;
  /// Also review each walk (plumb: refined poses) and compare its verdicts with a review from
  /// the true poses (WalkReviewJob.h).
  bool review = false;
};

struct WalkBenchWalk {
  std::uint64_t seed = 0;
  double lengthM = 0;
  int rooms = 0;
  int jumps = 0;
  double driftPercent = 0;
  double endDriftM = 0;  ///< The single registration's error at the end (the truth's).
};

struct WalkBenchMethod {
  std::string name;
  std::vector<WalkAccuracy> walks;
  double peakRssMb = 0;
  QJsonObject json() const;
};

struct WalkBenchOutcome {
  std::vector<WalkBenchWalk> walks;
  std::vector<WalkBenchMethod> methods;  ///< plumb, single.
  QJsonObject json() const;              ///< {"methods": {...}, "walks": [...]}
  std::string csv() const;               ///< One row per walk and method.
};

WalkBenchOutcome runWalkBench(const WalkBenchRequest& request, const Progress& progress);

}  // namespace plumb
