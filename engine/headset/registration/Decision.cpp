#include "headset/registration/Decision.h"

namespace plumb {

const char* registrationStatusName(RegistrationStatus status) {
  switch (status) {
    case RegistrationStatus::Registered:
      return "registered";
    case RegistrationStatus::Ambiguous:
      return "ambiguous";
    case RegistrationStatus::Failed:
      return "failed";
  }
  return "failed";
}

const char* runnerUpKindName(RunnerUpKind kind) {
  switch (kind) {
    case RunnerUpKind::None:
      return "";
    case RunnerUpKind::OtherRoom:
      return "other room";
    case RunnerUpKind::SameRoom:
      return "same room";
  }
  return "";
}

const char* registrationRefusalText(RegistrationRefusal refusal) {
  switch (refusal) {
    case RegistrationRefusal::None:
      return "";
    case RegistrationRefusal::EmptyInput:
      return "the scan or the pack is empty";
    case RegistrationRefusal::NoWorkspaceMatched:
      return "no workspace matched the scan";
    case RegistrationRefusal::ExplainsTooLittle:
      return "the best pose explains too little of the scan";
    case RegistrationRefusal::SameRoomAlternative:
      return "another pose in the same room fits nearly as well (symmetric or featureless room)";
    case RegistrationRefusal::OtherRoomAlternative:
      return "another room fits nearly as well";
    case RegistrationRefusal::TwinRooms:
      return "this room has a twin";
    case RegistrationRefusal::TooLittleStructure:
      return "the walls seen run too few ways to fix where the scan is";
    case RegistrationRefusal::NoRoomNearPrior:
      return "no room of the pack is near the expected pose";
    case RegistrationRefusal::PriorDisagrees:
      return "the scan fits the model only away from the expected pose";
    case RegistrationRefusal::PoseNotFixed:
      return "the surfaces seen fit as well with the pose moved a few centimetres: look at the "
             "corners and the walls across too";
  }
  return "";
}

bool disagreementFavoursBest(const DecisionRunnerUp& runnerUp, const RegistrationOptions& o) {
  return runnerUp.bestOnly >= o.minExclusiveShare &&
         runnerUp.runnerUpOnly <= o.maxExclusiveRatio * runnerUp.bestOnly;
}

Decision decideStatus(const DecisionBest& best, const DecisionRunnerUp& runnerUp,
                      const RegistrationOptions& options) {
  Decision d;
  d.margin = best.score > 0 ? (best.score - runnerUp.score) / best.score : 0.0;
  if (best.score <= 0 || best.fitness < options.minFitness || best.score < options.minScore) {
    d.status = RegistrationStatus::Failed;
    d.refusal = RegistrationRefusal::ExplainsTooLittle;
  } else if (best.planStructure < options.minPlanStructure) {
    d.status = RegistrationStatus::Failed;
    d.refusal = RegistrationRefusal::TooLittleStructure;
  } else if (best.firmness < options.minFirmness) {
    d.status = RegistrationStatus::Failed;
    d.refusal = RegistrationRefusal::PoseNotFixed;
  } else if (d.margin < options.minMargin &&
             (runnerUp.elsewhere || !disagreementFavoursBest(runnerUp, options))) {
    d.status = RegistrationStatus::Ambiguous;
    d.refusal = runnerUp.kind == RunnerUpKind::SameRoom ? RegistrationRefusal::SameRoomAlternative
                                                        : RegistrationRefusal::OtherRoomAlternative;
  } else {
    d.status = RegistrationStatus::Registered;
  }
  return d;
}

}  // namespace plumb
