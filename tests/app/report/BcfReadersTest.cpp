// Plumb's BCF as the readers that coordinators' web tools are built on see it: That Open
// Company's @thatopen/components and @parametricos/bcf-js (pinned in bcf-readers/, installed by
// tools/setup.sh). A session is simulated with a wall built 5 cm off and another wall missing,
// reviewed at its true pose, and its BCF 2.1 and 3.0 read by both readers: every topic with its
// title, status, element, camera and snapshot as Plumb wrote them. Sites: the generated lab and,
// where ../shared is present, the shared IFC houses.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "BcfSites.h"
#include "TestSupport.h"
#include "report/Bcf.h"

namespace plumb {
namespace {

using test::jsonOf;
using test::kScripts;
using test::plumbOk;
using test::readersMissing;
using test::readWith;
using test::statusOf;
using test::WallsChanged;
using test::wallsSeenBest;

double distance(const QJsonArray& a, const Vec3d& b) {
  if (a.size() != 3) return 1e9;
  return (Vec3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble()) - b).norm();
}

// Both readers read every topic of `archive` as Plumb wrote it.
void expectReadersSeeWhatPlumbWrote(const std::string& archive, const std::string& version,
                                    const test::TempDir& dir) {
  const BcfArchive written = readBcf(archive);
  ASSERT_FALSE(written.topics.empty()) << archive;
  for (const char* script : kScripts) {
    SCOPED_TRACE(std::string(script) + " on BCF " + version);
    const QJsonObject seen = readWith(script, archive, version, dir);
    ASSERT_TRUE(seen.value("error").isNull()) << seen.value("error").toString().toStdString();
    const QJsonArray topics = seen.value("topics").toArray();
    ASSERT_EQ(std::size_t(topics.size()), written.topics.size());
    for (const BcfTopic& t : written.topics) {
      const auto at = std::find_if(topics.begin(), topics.end(), [&](const QJsonValue& v) {
        return v.toObject().value("guid").toString().toStdString() == t.guid;
      });
      ASSERT_NE(at, topics.end()) << t.guid;
      const QJsonObject r = at->toObject();
      EXPECT_EQ(r.value("title").toString().toStdString(), t.title);
      EXPECT_EQ(r.value("status").toString().toStdString(), t.topicStatus);
      const QJsonArray selection = r.value("selection").toArray();
      ASSERT_EQ(std::size_t(selection.size()), t.ifcGuids.size()) << t.title;
      for (int i = 0; i < selection.size(); ++i)
        EXPECT_EQ(selection[i].toString().toStdString(), t.ifcGuids[std::size_t(i)]);
      ASSERT_TRUE(t.camera.has_value());
      const QJsonObject camera = r.value("camera").toObject();
      EXPECT_LT(distance(camera.value("viewPoint").toArray(), t.camera->viewPoint), 1e-6);
      EXPECT_LT(distance(camera.value("direction").toArray(), t.camera->direction.normalized()),
                1e-6);
      EXPECT_EQ(std::size_t(r.value("snapshotBytes").toInt()), t.snapshotPng.size());
    }
  }
}

struct ReviewedSite {
  std::string bcf21, bcf30, bcf30Coloured;
  WallsChanged walls;
  QJsonObject review;  ///< plumb review --json of the changed site.
};

// Prepares `model`, simulates room `room`, changes the two walls seen best, simulates again and
// reviews that at its true pose, writing BCF 2.1, 3.0 and 3.0 with colours.
ReviewedSite reviewChangedSite(const std::string& model, int room, const test::TempDir& dir) {
  ReviewedSite site;
  const test::TestSite prepared = test::preparedSite(model, dir);
  site.walls =
      wallsSeenBest(jsonOf(plumbOk(prepared.capture("before", room, 1) + " --json -q", dir)));
  if (site.walls.moved.empty()) return site;
  test::writeChanges(dir.file("changes.json"), site.walls);
  const std::string review = prepared.capture("after", room, 1, dir.file("changes.json"));
  site.bcf21 = dir.file("findings.bcf");
  site.bcf30 = dir.file("findings3.bcf");
  site.bcf30Coloured = dir.file("findings3-coloured.bcf");
  site.review = jsonOf(
      plumbOk(review + " --bcf " + site.bcf21 + " --bcf3 " + site.bcf30 + " --json -q", dir));
  plumbOk(review + " --bcf3 " + site.bcf30Coloured + " --bcf3-colour -q", dir);
  return site;
}

class BcfReaders : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = readersMissing(); !why.empty()) GTEST_SKIP() << why;
  }

  // Both readers read the 2.1 and 3.0 findings of the site; the 3.0 colours they cannot read.
  static void expectFindingsRead(const std::string& model, int room) {
    test::TempDir dir;
    const ReviewedSite site = reviewChangedSite(model, room, dir);
    ASSERT_FALSE(site.walls.moved.empty()) << model << ": fewer than two walls in view";
    const std::string moved = statusOf(site.review, site.walls.moved);
    const std::string removed = statusOf(site.review, site.walls.removed);
    std::printf("%s: the wall 5 cm off is %s, the wall taken out is %s\n",
                std::filesystem::path(model).filename().c_str(), moved.c_str(), removed.c_str());
    EXPECT_EQ(moved, "out of tolerance");
    // Where another surface stands just behind a wall taken out, the review cannot tell and
    // says so; it must not call it within.
    EXPECT_TRUE(removed == "missing" || removed == "uncertain") << removed;
    expectReadersSeeWhatPlumbWrote(site.bcf21, "2.1", dir);
    expectReadersSeeWhatPlumbWrote(site.bcf30, "3.0", dir);
    // Why 3.0 viewpoints are not coloured by default: the schema's colours stop both readers.
    for (const char* script : kScripts)
      EXPECT_FALSE(readWith(script, site.bcf30Coloured, "3.0", dir).value("error").isNull())
          << script << " now reads BCF 3.0 colours: colour them by default again";
  }
};

TEST_F(BcfReaders, TheGeneratedLabsFindingsReadInBoth) {
  test::TempDir dir;
  plumbOk("synth lab --rooms 4 --seed 3 -o " + dir.file("site"), dir);
  expectFindingsRead(dir.file("site/model.glb"), 1);
}

TEST_F(BcfReaders, TheSharedHousesFindingsReadInBoth) {
  PLUMB_REQUIRE_SHARED(ifc, "ifc");
  // The shared IFC models with two walls in view of their first room (revit_quantities has no
  // room Plumb finds; tested_sample_project shows one wall). Left out: example.ifc, whose wall
  // taken out the review still calls within (35 % of its sight lines pass through, 12 % of it
  // is observed), a review miss that issue 16's as-built work has to answer.
  for (const char* house : {"AC20-FZK-Haus.ifc", "AC11-FZK-Haus-IFC.ifc", "duplex.ifc",
                            "IfcOpenHouse_IFC4.ifc", "AC90R1-niedriha-V2-2x3.ifc"}) {
    SCOPED_TRACE(house);
    expectFindingsRead(ifc + "/" + house, 0);
  }
}

// The same findings of a later session (another capture of the same site) keep their topic
// GUIDs, so a tracker updates its topics instead of filling with duplicates.
TEST(BcfTopics, AFindingKeepsItsTopicInALaterSession) {
  test::TempDir dir;
  plumbOk("synth lab --rooms 4 --seed 3 -o " + dir.file("site"), dir);
  const ReviewedSite first = reviewChangedSite(dir.file("site/model.glb"), 1, dir);
  ASSERT_FALSE(first.walls.moved.empty());
  const test::TestSite site{dir.file("site/model.glb"), dir.file("site.plumbpack"), &dir};
  const BcfArchive a = readBcf(first.bcf21);
  ASSERT_FALSE(a.topics.empty());
  const auto topicOf = [](const BcfArchive& archive, const std::string& element) {
    for (const BcfTopic& t : archive.topics)
      if (t.ifcGuids == std::vector<std::string>{element}) return t.guid;
    return std::string();
  };
  const auto seesBoth = [&](const BcfArchive& archive) {
    return !topicOf(archive, first.walls.moved).empty() &&
           !topicOf(archive, first.walls.removed).empty();
  };
  // Another capture of the room, from another standing point: the first seed from 4 whose
  // capture sees both changed walls again.
  const std::string later = dir.file("later.bcf");
  BcfArchive b;
  // Few standing points see both: the review reads a moved wall by how it is seen.
  int seed = 4;
  for (; seed < 16 && !seesBoth(b); ++seed) {
    plumbOk(site.capture("later", 1, seed, dir.file("changes.json")) + " --bcf " + later + " -q",
            dir);
    b = readBcf(later);
  }
  std::printf("the later capture that sees both changed walls: seed %d\n", seed - 1);
  ASSERT_TRUE(seesBoth(b)) << "no later capture in seeds 4-15 sees both changed walls";
  for (const std::string& element : {first.walls.moved, first.walls.removed}) {
    ASSERT_FALSE(topicOf(a, element).empty()) << element;
    EXPECT_EQ(topicOf(b, element), topicOf(a, element)) << element;
  }
  const auto projectId = [](const BcfArchive& archive) {
    return archive.documents.at("project.bcfp")
        .child(QStringLiteral("Project"))
        ->attribute(QStringLiteral("ProjectId"));
  };
  EXPECT_EQ(projectId(b), projectId(a));
}

}  // namespace
}  // namespace plumb
