#pragma once
// `plumb bench registration`: random trials (room, heading, noise seed) simulated in a pack's
// rooms and registered, with success, false-confident rate, errors and times per method.

#include <QJsonObject>
#include <QString>
#include <vector>

#include "headset/registration/Registration.h"

namespace plumb {

struct RegistrationBenchRequest {
  QString packPath;
  QString modelPath;
  int trials = 20;
  std::uint64_t seed = 1;
  RegistrationOptions options;
};

struct TrialOutcome {
  int room = -1;
  int foundRoom = -1;
  std::string status;
  double translationErrorM = 0;
  double rotationErrorDeg = 0;
  double milliseconds = 0;  ///< Scan features + registration (the fused scan is the input).
  int truthRank = -1;       ///< Rank of the true room among the candidates (0 = first).
  double score = 0, margin = 0;
  std::string runnerUpKind;
  bool success = false;         ///< Registered, right room, < 5 cm and < 1 degree.
  bool falseConfident = false;  ///< Registered with a wrong room or pose.
};

struct MethodSummary {
  std::string name;
  std::vector<TrialOutcome> trials;
  QJsonObject json() const;
};

/// Runs the trials for Plumb's method; `progress` reports per trial.
MethodSummary runRegistrationTrials(const RegistrationBenchRequest& request,
                                    const Progress& progress);

/// Peak resident memory of this process so far, MB.
double peakRssMb();

}  // namespace plumb
