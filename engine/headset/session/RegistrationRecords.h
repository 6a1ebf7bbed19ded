#pragma once
// The session log's records of registrations (SessionLog.h): what plumb review, Studio's
// timeline and the device app read back. The app, the CLI and the C API write the same ones.
#include <string>

#include <nlohmann/json.hpp>

#include "headset/registration/RegistrationResult.h"
#include "headset/registration/WalkRegistration.h"

namespace plumb {

/// A "registration" record: the status, the room and the pose, and for `method` "geometry"
/// (not markers or by hand) the fit and the reason.
nlohmann::json registrationRecord(const RegistrationResult& result, const std::string& method);

/// A "walk registration" record of one registration along a walk, accepted or not, with why it
/// was made and where along the walk.
nlohmann::json walkAttemptRecord(const WalkAttempt& attempt);

}  // namespace plumb
