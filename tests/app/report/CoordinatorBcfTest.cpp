// A coordinator's archive brought up to date: an unexpected object seen again keeps its topic
// when its centre moved across a 0.5 m cell edge but stays within 0.5 m, gets a new one when it
// is farther; and the update never writes over an archive it reads.

#include <gtest/gtest.h>

#include <filesystem>

#include "TestSupport.h"
#include "headset/common/Error.h"
#include "report/BcfUpdate.h"
#include "report/CoordinatorBcf.h"

namespace plumb {
namespace {

using test::TempDir;

// A review of a floor (one element, within tolerance) with unexpected objects centred at
// `centres` (BIM frame), each 0.4 m wide and 1 m tall.
ReviewOutcome reviewWithObjectsAt(const std::vector<Vec3d>& centres) {
  ReviewOutcome r;
  r.model.elements.push_back({"0FloorGlobalId00000001", "IfcSlab", "Floor", "Level 0"});
  r.model.mesh.vertices = {{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}};
  r.model.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  r.model.triangleElement = {0, 0};
  r.elements.resize(1);
  r.elements[0].status = ElementStatus::Within;
  r.sensorCentre = Vec3f(0, -3, 1.6f);
  for (const Vec3d& c : centres) {
    UnexpectedCluster u;
    u.centroid = c.cast<float>();
    u.boundsMin = u.centroid - Vec3f(0.2f, 0.2f, 0.5f);
    u.boundsMax = u.centroid + Vec3f(0.2f, 0.2f, 0.5f);
    u.points = 400;
    u.nearestElement = 0;
    r.unexpected.push_back(u);
  }
  return r;
}

ReviewReportOptions reportOptions() {
  ReviewReportOptions o;
  o.author = "plumb@example.com";
  o.siteName = "Test site";
  o.snapshotWidth = 80;
  o.snapshotHeight = 60;
  return o;
}

BcfArchive firstReview(const std::vector<Vec3d>& centres, const TempDir& dir) {
  const std::string path = dir.file("first.bcf");
  writeReviewBcf(path, reviewWithObjectsAt(centres), reportOptions(), BcfVersion::V2_1);
  return readBcf(path);
}

BcfUpdateOptions later() {
  BcfUpdateOptions o;
  o.date = "2026-12-24T10:00:00Z";
  o.sessionName = "later";
  return o;
}

TEST(CoordinatorBcf, AnUnexpectedObjectKeepsItsTopicWithinHalfAMetre) {
  TempDir dir;
  const BcfArchive first = firstReview({{0.74, 1.0, 0.5}}, dir);
  ASSERT_EQ(first.topics.size(), 1u);
  ASSERT_TRUE(first.topics[0].place.has_value());  // read back from the description
  EXPECT_LT((*first.topics[0].place - Vec3d(0.74, 1.0, 0.5)).norm(), 0.006);
  const std::string guid = first.topics[0].guid;
  // Seen again 2 cm away, across a cell edge: another GUID, the same topic.
  const ReviewOutcome again = reviewWithObjectsAt({{0.76, 1.0, 0.5}});
  ASSERT_NE(reviewBcfTopics(again, reportOptions()).at(0).guid, guid);
  BcfArchive updated = first;
  const BcfUpdateSummary s = updateBcf(updated, again, reportOptions(), later());
  EXPECT_EQ(s.added, 0);
  EXPECT_EQ(s.stillOut, 1);
  EXPECT_EQ(s.matchedByPlace, 1);
  updated.topics = bcfTopicsOf(updated);
  ASSERT_EQ(updated.topics.size(), 1u);
  ASSERT_EQ(updated.topics[0].comments.size(), 1u);
  EXPECT_NE(updated.topics[0].comments[0].text.find("still there"), std::string::npos);
  // 66 cm away: another object, a new topic.
  BcfArchive farther = first;
  const BcfUpdateSummary f =
      updateBcf(farther, reviewWithObjectsAt({{1.40, 1.0, 0.5}}), reportOptions(), later());
  EXPECT_EQ(f.added, 1);
  EXPECT_EQ(f.matchedByPlace, 0);
  // Two objects near the first: the one in its cell keeps its topic by GUID; the other, though
  // within 0.5 m, does not take it too.
  BcfArchive two = first;
  const BcfUpdateSummary t = updateBcf(
      two, reviewWithObjectsAt({{0.76, 1.0, 0.5}, {0.70, 1.0, 0.5}}), reportOptions(), later());
  EXPECT_EQ(t.stillOut, 1);
  EXPECT_EQ(t.added, 1);
  EXPECT_EQ(t.matchedByPlace, 0);
}

TEST(CoordinatorBcf, AnArchiveReadIsNeverWrittenOver) {
  TempDir dir;
  firstReview({{0.74, 1.0, 0.5}}, dir);
  CoordinatorBcfRequest request;
  request.input = dir.file("first.bcf");
  request.outputs = {{dir.file("first.bcf"), std::nullopt}};
  const std::string before = test::readFile(request.input);
  try {
    updateCoordinatorBcf(request, reviewWithObjectsAt({}), reportOptions());
    FAIL() << "the input was accepted as an output";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), request.input);
  }
  EXPECT_EQ(test::readFile(request.input), before);
  // Nor through a folder of archives.
  request.input = dir.path().string();
  EXPECT_THROW(updateCoordinatorBcf(request, reviewWithObjectsAt({}), reportOptions()), Error);
  EXPECT_EQ(test::readFile(dir.file("first.bcf")), before);
  // A folder without archives is refused, naming it.
  const std::string empty = dir.file("empty");
  std::filesystem::create_directories(empty);
  try {
    bcfArchivesAt(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), empty);
    EXPECT_NE(std::string(e.what()).find("no .bcf or .bcfzip"), std::string::npos);
  }
}

}  // namespace
}  // namespace plumb
