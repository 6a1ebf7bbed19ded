#pragma once
// The options several commands share, declared once: --json, -q/--quiet, --threads, --device,
// the pack / model / session inputs, and the registration engine's options.

#include <QJsonObject>
#include <functional>
#include <vector>

#include "cli/Arguments.h"
#include "cli/CommandSpec.h"
#include "headset/capture/ScanFusion.h"
#include "headset/registration/Registration.h"

namespace plumb::cli {

OptionSpec jsonFlag(const QString& help = QStringLiteral("Print JSON."));
/// With --json, prints `json`; otherwise calls `printText`. Returns the exit code (0).
int printOutcome(const Arguments& args, const QJsonObject& json,
                 const std::function<void()>& printText);
OptionSpec quietFlag();
OptionSpec threadsOption();
/// -o/--output, required.
OptionSpec outputOption(const QString& valueName, const QString& help);
/// --device NAME, required.
OptionSpec deviceOption();
OptionSpec packOption(const QString& help = QStringLiteral("Pack of the site."));
OptionSpec modelOption(const QString& help);
/// --session DIR, required.
OptionSpec sessionOption();
/// --expected-pose FILE, --expected-radius M, --expected-heading DEG: a pose prior
/// (RegistrationPrior::pose), which makes registration a local search near it.
std::vector<OptionSpec> expectedPoseOptions();
void readExpectedPose(const Arguments& args, RegistrationOptions& options);
/// --workspace WORKSPACE: search that workspace only (an index or a name as the pack lists it).
OptionSpec workspaceOption();
/// --near WORKSPACE: the room the user is near, which decides between twin rooms.
OptionSpec nearOption();

/// The RANSAC stages: --coarse-iterations, --fine-iterations, --candidates.
std::vector<OptionSpec> ransacOptions();
void readRansacOptions(const Arguments& args, RegistrationOptions& options);

/// What `register` and `session replay` share: --seed, the RANSAC stages, --max-range and
/// --edge-tau.
std::vector<OptionSpec> engineOptions();
void readEngineOptions(const Arguments& args, RegistrationOptions& options, FusionOptions& fusion);

}  // namespace plumb::cli
