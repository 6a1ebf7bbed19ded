#pragma once
// `plumb session replay` as a function: a recorded session played back frame by frame on the
// desktop, with the headset's engine registering the sweep as it grows. Each step shows how far
// the head had moved and what the engine makes of the frames so far; the last is compared with
// the registration the headset recorded, and a disagreement beyond tolerance is reported.
//
// The replay can start at a later frame than the recording did (a different start) and run the
// engine with other parameters, to confirm or correct the headset's result.

#include <QJsonObject>
#include <QString>

#include "core/RegisterJob.h"

namespace plumb {

struct ReplayRequest {
  QString packPath;
  QString sessionFolder;
  int firstFrame = 0;  ///< The replay's start.
  int lastFrame = -1;  ///< -1: the last frame.
  int step = 10;       ///< Frames between registrations.
  RegistrationOptions options;
  FusionOptions fusion;
  double agreeTranslationM = 0.02;
  double agreeRotationDeg = 0.5;
};

/// "steps": one per registration (frames used, time, head position, status, room, fitness,
/// margin, difference to the recorded and to the true pose where known); "recorded"; "final";
/// "agrees" (with the recorded registration, when there is one); "firstRegisteredFrame".
/// Throws Error for an unreadable pack or recording or a frame range outside the recording.
QJsonObject replaySession(const ReplayRequest& request, const Progress& progress);

}  // namespace plumb
