// decideStatus at and around each of its thresholds, with the refusal each outcome carries,
// and the thresholds read from the options rather than from the code.

#include <gtest/gtest.h>

#include <string>

#include "headset/registration/Decision.h"

namespace plumb {
namespace {

constexpr double kJustBelow = 1e-9;

/// The rule with thresholds the scores below sit around (minScore 0.6, the disagreement rule
/// on at 2 %); the tests read every threshold from the options, whatever the shipped values.
RegistrationOptions defaults() {
  RegistrationOptions o;
  o.minScore = 0.6;
  o.minExclusiveShare = 0.02;
  return o;
}

/// A runner-up whose score gives `margin` against a best of `bestScore`.
DecisionRunnerUp runnerUpAt(double bestScore, double margin, RunnerUpKind kind) {
  return {bestScore * (1.0 - margin), kind};
}

TEST(Decision, ConfidentPoseIsRegisteredWithNoRefusal) {
  const Decision d =
      decideStatus({0.9, 0.8}, runnerUpAt(0.8, 0.5, RunnerUpKind::OtherRoom), defaults());
  EXPECT_EQ(d.status, RegistrationStatus::Registered);
  EXPECT_EQ(d.refusal, RegistrationRefusal::None);
  EXPECT_NEAR(d.margin, 0.5, 1e-12);
  EXPECT_STREQ(registrationRefusalText(d.refusal), "");
}

TEST(Decision, NoRunnerUpGivesTheWholeScoreAsMargin) {
  const Decision d = decideStatus({0.9, 0.8}, {}, defaults());
  EXPECT_EQ(d.status, RegistrationStatus::Registered);
  EXPECT_DOUBLE_EQ(d.margin, 1.0);
}

TEST(Decision, EachThresholdIsInclusiveAtItsValue) {
  const RegistrationOptions o = defaults();
  EXPECT_EQ(decideStatus({o.minFitness, o.minScore}, {}, o).status, RegistrationStatus::Registered);
  RegistrationOptions exact = o;
  exact.minMargin = 0.125;  // binary-exact, so that the margin below is exactly it
  const Decision d = decideStatus({0.9, 1.0}, {0.875, RunnerUpKind::SameRoom}, exact);
  EXPECT_DOUBLE_EQ(d.margin, 0.125);
  EXPECT_EQ(d.status, RegistrationStatus::Registered);
}

TEST(Decision, FitnessJustBelowItsMinimumFailsWhateverTheMargin) {
  const RegistrationOptions o = defaults();
  const Decision d = decideStatus({o.minFitness - kJustBelow, 0.95}, {}, o);
  EXPECT_EQ(d.status, RegistrationStatus::Failed);
  EXPECT_EQ(d.refusal, RegistrationRefusal::ExplainsTooLittle);
  EXPECT_STREQ(registrationRefusalText(d.refusal), "the best pose explains too little of the scan");
}

TEST(Decision, ScoreJustBelowItsMinimumFails) {
  const RegistrationOptions o = defaults();
  const Decision d = decideStatus({0.9, o.minScore - kJustBelow}, {}, o);
  EXPECT_EQ(d.status, RegistrationStatus::Failed);
  EXPECT_EQ(d.refusal, RegistrationRefusal::ExplainsTooLittle);
}

TEST(Decision, FailingTakesPrecedenceOverAmbiguity) {
  const RegistrationOptions o = defaults();
  const Decision d =
      decideStatus({0.9, o.minScore - kJustBelow}, runnerUpAt(0.5, 0.0, RunnerUpKind::SameRoom), o);
  EXPECT_EQ(d.status, RegistrationStatus::Failed);
  EXPECT_EQ(d.refusal, RegistrationRefusal::ExplainsTooLittle);
}

TEST(Decision, MarginJustBelowItsMinimumIsAmbiguousAndNamesTheRunnerUpsKind) {
  const RegistrationOptions o = defaults();
  const double score = 0.8;
  const double margin = o.minMargin - 1e-6;
  const Decision same =
      decideStatus({0.9, score}, runnerUpAt(score, margin, RunnerUpKind::SameRoom), o);
  EXPECT_EQ(same.status, RegistrationStatus::Ambiguous);
  EXPECT_EQ(same.refusal, RegistrationRefusal::SameRoomAlternative);
  const Decision other =
      decideStatus({0.9, score}, runnerUpAt(score, margin, RunnerUpKind::OtherRoom), o);
  EXPECT_EQ(other.status, RegistrationStatus::Ambiguous);
  EXPECT_EQ(other.refusal, RegistrationRefusal::OtherRoomAlternative);
  EXPECT_NE(std::string(registrationRefusalText(same.refusal)),
            registrationRefusalText(other.refusal));
}

TEST(Decision, ARunnerUpThatScoresHigherGivesANegativeMargin) {
  const Decision d = decideStatus({0.9, 0.7}, {0.77, RunnerUpKind::OtherRoom}, defaults());
  EXPECT_EQ(d.status, RegistrationStatus::Ambiguous);
  EXPECT_NEAR(d.margin, -0.1, 1e-12);
}

TEST(Decision, AClearDisagreementRegistersWithinTheMargin) {
  const RegistrationOptions o = defaults();
  DecisionRunnerUp turned = runnerUpAt(0.8, o.minMargin / 2, RunnerUpKind::SameRoom);
  // The best pose explains 5 % of the scan the turned one does not, the turned one half the
  // largest ratio of that.
  turned.bestOnly = 0.05;
  turned.runnerUpOnly = 0.05 * o.maxExclusiveRatio / 2;
  ASSERT_TRUE(disagreementFavoursBest(turned, o));
  const Decision d = decideStatus({0.9, 0.8}, turned, o);
  EXPECT_EQ(d.status, RegistrationStatus::Registered);
  EXPECT_EQ(d.refusal, RegistrationRefusal::None);
  EXPECT_NEAR(d.margin, o.minMargin / 2, 1e-12);
}

TEST(Decision, AnotherPlaceOfTheRoomWithinTheMarginIsAmbiguousWhateverTheDisagreement) {
  const RegistrationOptions o = defaults();
  DecisionRunnerUp place = runnerUpAt(0.8, o.minMargin / 2, RunnerUpKind::SameRoom);
  place.bestOnly = 0.05;
  place.runnerUpOnly = 0.05 * o.maxExclusiveRatio / 2;
  place.elsewhere = true;  // it could not have won: the disagreement cannot settle it
  ASSERT_TRUE(disagreementFavoursBest(place, o));
  const Decision d = decideStatus({0.9, 0.8}, place, o);
  EXPECT_EQ(d.status, RegistrationStatus::Ambiguous);
  EXPECT_EQ(d.refusal, RegistrationRefusal::SameRoomAlternative);
  // Beyond the margin it is no rival.
  DecisionRunnerUp far = runnerUpAt(0.8, 1.5 * o.minMargin, RunnerUpKind::SameRoom);
  far.elsewhere = true;
  EXPECT_EQ(decideStatus({0.9, 0.8}, far, o).status, RegistrationStatus::Registered);
}

TEST(Decision, ADisagreementThatIsSmallOrTwoSidedStaysAmbiguous) {
  const RegistrationOptions o = defaults();
  DecisionRunnerUp runnerUp = runnerUpAt(0.8, o.minMargin / 2, RunnerUpKind::OtherRoom);
  runnerUp.bestOnly = o.minExclusiveShare - kJustBelow;  // too little to tell
  EXPECT_EQ(decideStatus({0.9, 0.8}, runnerUp, o).status, RegistrationStatus::Ambiguous);
  runnerUp.bestOnly = 0.1;  // each explains much the other does not
  runnerUp.runnerUpOnly = o.maxExclusiveRatio * 0.1 + 1e-6;
  EXPECT_EQ(decideStatus({0.9, 0.8}, runnerUp, o).status, RegistrationStatus::Ambiguous);
  runnerUp.runnerUpOnly = o.maxExclusiveRatio * 0.1;  // inclusive at the ratio
  EXPECT_EQ(decideStatus({0.9, 0.8}, runnerUp, o).status, RegistrationStatus::Registered);
}

TEST(Decision, ADisagreementDoesNotRescueAPoseThatExplainsTooLittle) {
  const RegistrationOptions o = defaults();
  DecisionRunnerUp runnerUp = runnerUpAt(0.5, 0.0, RunnerUpKind::SameRoom);
  runnerUp.bestOnly = 0.3;
  const Decision d = decideStatus({0.9, o.minScore - kJustBelow}, runnerUp, o);
  EXPECT_EQ(d.status, RegistrationStatus::Failed);
  EXPECT_EQ(d.refusal, RegistrationRefusal::ExplainsTooLittle);
}

TEST(Decision, WallsThatRunTooFewWaysFailWithTheirOwnReason) {
  RegistrationOptions o = defaults();
  o.minPlanStructure = 0.05;
  const Decision corridor = decideStatus({0.95, 0.95, o.minPlanStructure - kJustBelow}, {}, o);
  EXPECT_EQ(corridor.status, RegistrationStatus::Failed);
  EXPECT_EQ(corridor.refusal, RegistrationRefusal::TooLittleStructure);
  EXPECT_STREQ(registrationRefusalText(corridor.refusal),
               "the walls seen run too few ways to fix where the scan is");
  EXPECT_EQ(decideStatus({0.95, 0.95, o.minPlanStructure}, {}, o).status,
            RegistrationStatus::Registered);
  // A score that explains too little is said first.
  EXPECT_EQ(decideStatus({0.95, o.minScore - kJustBelow, 0.0}, {}, o).refusal,
            RegistrationRefusal::ExplainsTooLittle);
}

TEST(Decision, APoseTheScanDoesNotFixFailsWithWhatToDo) {
  RegistrationOptions o = defaults();
  o.minFirmness = 0.03;
  const Decision slide = decideStatus({0.95, 0.95, 0.3, o.minFirmness - kJustBelow}, {}, o);
  EXPECT_EQ(slide.status, RegistrationStatus::Failed);
  EXPECT_EQ(slide.refusal, RegistrationRefusal::PoseNotFixed);
  EXPECT_NE(std::string(registrationRefusalText(slide.refusal)).find("corners"), std::string::npos);
  EXPECT_EQ(decideStatus({0.95, 0.95, 0.3, o.minFirmness}, {}, o).status,
            RegistrationStatus::Registered);
  // Walls that run too few ways are said first; off (0), firmness refuses nothing.
  o.minPlanStructure = 0.05;
  EXPECT_EQ(decideStatus({0.95, 0.95, 0.0, 0.0}, {}, o).refusal,
            RegistrationRefusal::TooLittleStructure);
  o.minPlanStructure = 0.0;
  o.minFirmness = 0.0;
  EXPECT_EQ(decideStatus({0.95, 0.95, 0.3, 0.0}, {}, o).status, RegistrationStatus::Registered);
}

TEST(Decision, AZeroScoreFailsEvenWithNoMinimum) {
  RegistrationOptions o = defaults();
  o.minFitness = o.minScore = 0;  // a pose that explains nothing is not a pose
  const Decision d = decideStatus({0.0, 0.0}, {}, o);
  EXPECT_DOUBLE_EQ(d.margin, 0.0);
  EXPECT_EQ(d.status, RegistrationStatus::Failed);
  EXPECT_EQ(d.refusal, RegistrationRefusal::ExplainsTooLittle);
}

TEST(Decision, ThresholdsComeFromTheOptions) {
  RegistrationOptions o = defaults();
  const DecisionBest best{0.5, 0.5};
  const DecisionRunnerUp runnerUp = runnerUpAt(0.5, 0.05, RunnerUpKind::OtherRoom);
  EXPECT_EQ(decideStatus(best, runnerUp, o).status, RegistrationStatus::Failed);  // 0.5 < 0.6
  o.minScore = 0.4;
  EXPECT_EQ(decideStatus(best, runnerUp, o).status, RegistrationStatus::Ambiguous);  // 5 % < 10 %
  o.minMargin = 0.04;
  EXPECT_EQ(decideStatus(best, runnerUp, o).status, RegistrationStatus::Registered);
  o.minFitness = 0.6;
  EXPECT_EQ(decideStatus(best, runnerUp, o).status, RegistrationStatus::Failed);
}

TEST(Decision, NamesAreTheOnesTheLogAndTheBenchWrite) {
  EXPECT_STREQ(registrationStatusName(RegistrationStatus::Registered), "registered");
  EXPECT_STREQ(registrationStatusName(RegistrationStatus::Ambiguous), "ambiguous");
  EXPECT_STREQ(registrationStatusName(RegistrationStatus::Failed), "failed");
  EXPECT_STREQ(runnerUpKindName(RunnerUpKind::None), "");
  EXPECT_STREQ(runnerUpKindName(RunnerUpKind::OtherRoom), "other room");
  EXPECT_STREQ(runnerUpKindName(RunnerUpKind::SameRoom), "same room");
}

}  // namespace
}  // namespace plumb
