// The walkthrough commands as users and scripts call them: `plumb simulate --walk`,
// `plumb register --walk`, `plumb review --walk` and `plumb bench walk`.

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonObject>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "app/cli/CliFixture.h"

namespace {

using namespace plumb::test;

// The walk's contract, as scripts read it: truth.json keeps the first frame's T_bim_from_world
// at the top and gives every frame's in framePoses, with the recording's FILETIME timestamps
// written as exact integers; a building without the rooms asked for is refused saying so.
TEST_F(Cli, SimulateAWalkWritesEveryFramesPoseWithExactTimestamps) {
  const std::string walk = siteDir->file("walk");
  const std::string common = "simulate --walk --model " + siteDir->file("site/model.glb") +
                             " --pack " + siteDir->file("site.plumbpack") + " --seed 2 -q";
  const Result sim = runPlumb(
      common + " --walk-length 12 --walk-rooms 3 --walk-fps 1 -o " + walk + " --json", *siteDir);
  ASSERT_EQ(sim.status, 0) << sim.err;
  const QJsonObject summary = json(sim.out);
  EXPECT_TRUE(summary.value("walk").toBool());
  EXPECT_GE(summary.value("lengthM").toDouble(), 12.0);
  EXPECT_GE(summary.value("rooms").toInt(), 3);
  const std::string text = slurp(walk + "/truth.json");
  const QJsonObject truth = json(text);
  const QJsonArray poses = truth.value("framePoses").toArray();
  ASSERT_EQ(poses.size(), summary.value("frames").toInt());
  EXPECT_EQ(truth.value("T_bim_from_world").toArray(),
            poses[0].toObject().value("T_bim_from_world").toArray());
  EXPECT_GE(truth.value("rooms").toArray().size(), 3);
  // Each frame of the pose file, by its exact timestamp, has its pose in the truth.
  std::istringstream rig2world(slurp(walk + "/Depth Long Throw_rig2world.txt"));
  std::string line;
  int frames = 0;
  while (std::getline(rig2world, line)) {
    const std::string stamp = line.substr(0, line.find(','));
    ASSERT_EQ(stamp.size(), 18u) << line;
    EXPECT_NE(text.find("\"timestamp\": " + stamp + ","), std::string::npos) << stamp;
    ++frames;
  }
  EXPECT_EQ(frames, poses.size());

  const Result tooMany =
      runPlumb(common + " --walk-rooms 40 -o " + siteDir->file("walk-40"), *siteDir);
  EXPECT_EQ(tooMany.status, 2);
  EXPECT_NE(tooMany.err.find("40 rooms is not possible"), std::string::npos) << tooMany.err;
  EXPECT_FALSE(std::filesystem::exists(siteDir->file("walk-40")));
  const Result both = runPlumb(common + " --room 1 -o " + siteDir->file("walk-room"), *siteDir);
  EXPECT_EQ(both.status, 1) << both.err;
}

// A walk registered along the way, and the walk benchmark, as scripts read them: every
// registration with why it was made, the rooms visited, the error where each room was entered
// against the truth; the benchmark's two methods with the keys its contract names.
TEST_F(Cli, RegisterAndBenchAWalk) {
  const std::string walk = siteDir->file("walk-register");
  const std::string site =
      " --model " + siteDir->file("site/model.glb") + " --pack " + siteDir->file("site.plumbpack");
  const std::string shape = " --walk-length 12 --walk-rooms 3 --walk-fps 2";
  ASSERT_EQ(runPlumb("simulate --walk" + site + shape + " --seed 5 -q -o " + walk, *siteDir).status,
            0);
  const Result reg = runPlumb("register --walk --pack " + siteDir->file("site.plumbpack") +
                                  " --session " + walk + " --json -q",
                              *siteDir);
  ASSERT_EQ(reg.status, 0) << reg.err;
  const QJsonObject r = json(reg.out);
  EXPECT_TRUE(r.value("walk").toBool());
  ASSERT_FALSE(r.value("attempts").toArray().isEmpty());
  const QJsonObject first = r.value("attempts").toArray().first().toObject();
  for (const char* key : {"frame", "timestamp", "why", "kidnapped", "accepted", "status", "reason",
                          "workspaceName", "movedM", "ms"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_EQ(first.value("why").toString(), "the walk's start");
  EXPECT_TRUE(r.contains("rooms") && r.contains("segments") && r.contains("breaks"));
  const QJsonObject truth = r.value("errorToTruth").toObject();
  EXPECT_GE(truth.value("rooms_entered").toInt(), 1);
  const Result text = runPlumb("register --walk --record --pack " +
                                   siteDir->file("site.plumbpack") + " --session " + walk + " -q",
                               *siteDir);
  EXPECT_NE(text.out.find("Rooms visited:"), std::string::npos) << text.out;
  // --record: the session log keeps every registration of the walk.
  const std::string log = slurp(walk + "/plumb-session.log");
  std::size_t records = 0;
  for (std::size_t at = log.find("\"walk registration\""); at != std::string::npos;
       at = log.find("\"walk registration\"", at + 1))
    ++records;
  EXPECT_EQ(records, std::size_t(r.value("attempts").toArray().size()));

  const Result bench =
      runPlumb("bench walk" + site + shape + " --walks 1 --seed 5 --review --json -q --work " +
                   siteDir->file("bench-walk"),
               *siteDir);
  ASSERT_EQ(bench.status, 0) << bench.err;
  const QJsonObject methods = json(bench.out).value("methods").toObject();
  for (const char* method : {"plumb", "single"}) {
    const QJsonObject m = methods.value(method).toObject();
    for (const char* key :
         {"walks", "median_room_t_err_m", "p95_room_t_err_m", "median_room_r_err_deg",
          "wrong_reregistrations", "median_reregister_ms", "peak_rss_mb"})
      EXPECT_TRUE(m.contains(key)) << method << " " << key;
    EXPECT_EQ(m.value("walks").toInt(), 1) << method;
    EXPECT_GT(m.value("peak_rss_mb").toDouble(), 1.0) << method;
  }
  // --review: the walk's verdicts against a review from the true poses (plumb only).
  const QJsonObject plumbMethod = methods.value("plumb").toObject();
  EXPECT_GT(plumbMethod.value("review_elements").toInt(), 0);
  for (const char* key : {"review_same_share", "unrefined_review_same_share"}) {
    EXPECT_GE(plumbMethod.value(key).toDouble(-1), 0.0) << key;
    EXPECT_LE(plumbMethod.value(key).toDouble(2), 1.0) << key;
  }
  EXPECT_FALSE(methods.value("single").toObject().contains("review_elements"));
  EXPECT_FALSE(std::filesystem::exists(siteDir->file("bench-walk/walk5")));
}

// A walk reviewed with each frame in its own pose, as scripts and coordinators read it: the rooms
// visited, the rooms each element was seen from (JSON and CSV), and against the simulator's
// truth how many verdicts a review from the true poses shares; a pose set by hand is a sweep's.
TEST_F(Cli, ReviewAWalkNamesTheRoomsEachElementWasSeenFrom) {
  const std::string walk = siteDir->file("walk-review");
  const std::string site =
      " --model " + siteDir->file("site/model.glb") + " --pack " + siteDir->file("site.plumbpack");
  ASSERT_EQ(runPlumb("simulate --walk" + site +
                         " --walk-length 12 --walk-rooms 3 --walk-fps 2 --seed 5 -q -o " + walk,
                     *siteDir)
                .status,
            0);
  const std::string csv = siteDir->file("walk-review.csv");
  const Result review = runPlumb(
      "review --walk" + site + " --session " + walk + " --csv " + csv + " --json -q", *siteDir);
  ASSERT_EQ(review.status, 0) << review.err;
  const QJsonObject r = json(review.out);
  const QJsonArray visited = r.value("roomsVisited").toArray();
  ASSERT_FALSE(visited.isEmpty());
  EXPECT_EQ(visited.size(), r.value("walk").toObject().value("rooms").toArray().size());
  int seen = 0;
  for (const auto& e : r.value("elements").toArray()) {
    ASSERT_TRUE(e.toObject().contains("seenFrom"));
    for (const auto& room : e.toObject().value("seenFrom").toArray()) {
      ++seen;
      EXPECT_FALSE(room.toString().isEmpty());
    }
  }
  EXPECT_GT(seen, 0) << "no element names a room it was seen from";
  EXPECT_GT(r.value("framesReviewed").toInt(), 0);
  EXPECT_GE(r.value("refinement").toObject().value("windows").toInt(), 1);
  const QJsonObject truth = r.value("againstTruth").toObject();
  EXPECT_GT(truth.value("elements").toInt(), 0);
  EXPECT_LE(truth.value("same").toInt(), truth.value("elements").toInt());
  EXPECT_EQ(truth.value("differing").toArray().size(),
            truth.value("elements").toInt() - truth.value("same").toInt());
  EXPECT_LT(truth.value("median_pose_t_err_m").toDouble(), 0.05);
  const std::string table = slurp(csv);
  EXPECT_NE(table.substr(0, table.find('\n')).find(",status,seen_from"), std::string::npos)
      << table.substr(0, 400);

  std::ofstream(siteDir->file("pose.json")) << "{\"T_bim_from_world\": [1,0,0,0, 0,1,0,0, "
                                               "0,0,1,0, 0,0,0,1]}";
  const Result byHand = runPlumb("review --walk" + site + " --session " + walk + " --pose-file " +
                                     siteDir->file("pose.json") + " -q",
                                 *siteDir);
  EXPECT_NE(byHand.status, 0);
  EXPECT_NE(byHand.err.find("--pose-file"), std::string::npos) << byHand.err;
}

}  // namespace
