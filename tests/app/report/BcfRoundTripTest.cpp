// BCF both ways (plumb review --bcf-in): a review finds a wall built 5 cm off and a missing
// element; a coordinator's tracker closes the first topic and comments on the second, as the
// official test cases write such edits; a later session has the wall fixed; Plumb's review of it
// marks the wall verified, keeps the missing element open with its new figures, keeps every GUID
// and the tracker's edits, and writes an archive the schemas accept. In BCF 2.1 and 3.0.

#include <gtest/gtest.h>

#include <QJsonObject>
#include <set>

#include "BcfSites.h"
#include "TestSupport.h"
#include "report/Bcf.h"

namespace plumb {
namespace {

using test::jsonOf;
using test::plumbOk;

const char* const kTrackerComment = "Contractor: the wall was rebuilt on its line.";

// Plumb's topic selecting `element` (labelled Plumb, as Plumb writes them).
const BcfTopic* topicOf(const BcfArchive& archive, const std::string& element) {
  for (const BcfTopic& t : archive.topics)
    if (!t.ifcGuids.empty() && t.ifcGuids.front() == element &&
        std::find(t.labels.begin(), t.labels.end(), "Plumb") != t.labels.end())
      return &t;
  return nullptr;
}

XmlNode& topicNode(BcfArchive& archive, const std::string& guid) {
  XmlNode& markup = archive.documents.at(guid + "/markup.bcf");
  for (XmlNode& c : markup.children)
    if (c.name == QLatin1String("Topic")) return c;
  throw std::runtime_error("no Topic in " + guid);
}

// The comments of a topic, in order (2.1: Markup > Comment; 3.0: Topic > Comments > Comment).
std::vector<std::string> commentsOf(const BcfArchive& archive, const std::string& guid) {
  const XmlNode& markup = archive.documents.at(guid + "/markup.bcf");
  std::vector<const XmlNode*> nodes = markup.childrenNamed(QStringLiteral("Comment"));
  if (const XmlNode* topic = markup.child(QStringLiteral("Topic")))
    if (const XmlNode* list = topic->child(QStringLiteral("Comments")))
      nodes = list->childrenNamed(QStringLiteral("Comment"));
  std::vector<std::string> texts;
  texts.reserve(nodes.size());
  for (const XmlNode* c : nodes)
    texts.push_back(c->childText(QStringLiteral("Comment")).toStdString());
  return texts;
}

bool contains(const std::vector<std::string>& texts, const std::string& part) {
  return std::any_of(texts.begin(), texts.end(),
                     [&](const std::string& t) { return t.find(part) != std::string::npos; });
}

// What a tracker does: closes the wall's topic and comments on the missing element's, in the form
// of the official test cases (a Comment with Date, Author and Comment).
void editAsATracker(BcfArchive& archive, const std::string& closeGuid,
                    const std::string& commentGuid, bool v3) {
  topicNode(archive, closeGuid)
      .setAttribute(QStringLiteral("TopicStatus"), QStringLiteral("Closed"));
  XmlNode comment(QStringLiteral("Comment"));
  comment.setAttribute(QStringLiteral("Guid"),
                       QStringLiteral("3b5e5d6c-8c1e-4c36-9a43-0b7f3c1f2a11"));
  comment.add(QStringLiteral("Date"), QStringLiteral("2026-12-19T09:00:00Z"));
  comment.add(QStringLiteral("Author"), QStringLiteral("coordinator@example.com"));
  comment.add(QStringLiteral("Comment"), QLatin1String(kTrackerComment));
  if (v3) {
    XmlNode& topic = topicNode(archive, commentGuid);
    auto at = std::find_if(topic.children.begin(), topic.children.end(),
                           [](const XmlNode& c) { return c.name == QLatin1String("Viewpoints"); });
    XmlNode comments(QStringLiteral("Comments"));
    comments.children.push_back(comment);
    topic.children.insert(at, comments);
  } else {
    XmlNode& markup = archive.documents.at(commentGuid + "/markup.bcf");
    auto at = std::find_if(markup.children.begin(), markup.children.end(),
                           [](const XmlNode& c) { return c.name == QLatin1String("Viewpoints"); });
    markup.children.insert(at, comment);
  }
}

// Every markup (and 3.0's extensions) validates against the schema of its version, when xmllint and
// the schemas are at hand.
void expectMarkupsValid(const std::string& archive, bool v3, const test::TempDir& dir) {
  const std::string schemas = test::sharedData(std::string("bcf/") + (v3 ? "3.0" : "2.1"));
  if (schemas.empty() || std::system("command -v xmllint > /dev/null 2>&1") != 0 ||
      std::system("command -v unzip > /dev/null 2>&1") != 0) {
    std::printf("markup schema check skipped: xmllint, unzip or ../shared missing\n");
    return;
  }
  const std::string out = dir.file(v3 ? "x3" : "x2");
  ASSERT_EQ(std::system(("rm -rf '" + out + "' && mkdir -p '" + out + "' && cd '" + out +
                         "' && unzip -q '" + archive + "'")
                            .c_str()),
            0);
  std::vector<std::pair<std::string, std::string>> files;  // document, schema
  for (const BcfTopic& t : readBcf(archive).topics)
    files.emplace_back(t.guid + "/markup.bcf", "markup.xsd");
  if (v3) files.emplace_back("extensions.xml", "extensions.xsd");
  for (const auto& [file, schema] : files) {
    const std::string command = "xmllint --noout --schema '" + schemas + "/" + schema + "' '" +
                                out + "/" + file + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << file << " against " << schema;
  }
}

class BcfRoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(BcfRoundTrip, AFixedWallIsVerifiedAndAMissingElementStaysOpen) {
  const bool v3 = GetParam();
  test::TempDir dir;
  plumbOk("synth lab --rooms 4 --seed 3 -o " + dir.file("site"), dir);
  const test::TestSite site = test::preparedSite(dir.file("site/model.glb"), dir);
  const auto simulate = [&](const std::string& name, const std::string& changes) {
    return site.capture(name, 2, 1, changes);  // room 2, the same capture each time
  };
  // The wall seen best is built 5 cm off; the duct or column seen best is left out (taking
  // out a second wall would leave the first alone to fix its direction, and uncertain).
  const QJsonObject asDesigned = jsonOf(plumbOk(simulate("as-designed", "") + " --json -q", dir));
  const test::WallsChanged walls{test::seenBest(asDesigned, {"IfcWall"}, true),
                                 test::seenBest(asDesigned, {"IfcDuct", "IfcColumn"}, true)};
  ASSERT_FALSE(walls.moved.empty() || walls.removed.empty())
      << "room 2 shows no wall and no duct or column within tolerance";

  // 1. The first review finds the wall 5 cm off and the missing element.
  test::writeChanges(dir.file("first.json"), walls);
  const std::string first = dir.file("first.bcf"), flag = v3 ? " --bcf3 " : " --bcf ";
  plumbOk(simulate("first", dir.file("first.json")) + flag + first + " -q", dir);
  BcfArchive archive = readBcf(first);
  const BcfTopic* wall = topicOf(archive, walls.moved);
  const BcfTopic* missing = topicOf(archive, walls.removed);
  ASSERT_TRUE(wall && missing) << "the first review did not find both changes";
  const std::string wallGuid = wall->guid, missingGuid = missing->guid;
  std::set<std::string> guids;
  for (const BcfTopic& t : archive.topics) guids.insert(t.guid);

  // 2. The tracker closes the wall's topic and comments on the missing element's.
  editAsATracker(archive, wallGuid, missingGuid, v3);
  // and the tracker's own topic on the same wall, about something else.
  BcfTopic paint;
  paint.guid = stableUuid("tracker topic");
  paint.viewpointGuid = stableUuid("tracker topic viewpoint");
  paint.title = "Paint the wall white";
  paint.topicType = "Issue";
  paint.topicStatus = "Open";
  paint.author = "coordinator@example.com";
  paint.creationDate = "2026-12-19T09:05:00Z";
  paint.ifcGuids = {walls.moved};
  paint.camera = BcfCamera{};
  addBcfTopic(archive, BcfProject{}, paint, v3 ? BcfVersion::V3_0 : BcfVersion::V2_1);
  guids.insert(paint.guid);
  const std::string edited = dir.file("edited.bcf");
  writeBcfArchive(edited, archive);

  // 3. and 4. A later session has the wall fixed; its review brings the archive up to date.
  test::writeChanges(dir.file("later.json"), walls, true);
  const std::string later = simulate("later", dir.file("later.json"));
  const std::string updated = dir.file("updated.bcf");
  const QJsonObject summary =
      jsonOf(plumbOk(later + " --bcf-in " + edited + " --bcf-out " + updated + " --json -q", dir));
  const QJsonObject counts = summary.value("bcfUpdate").toObject();
  std::printf("BCF %s: %d verified, %d still out, %d added, %d closed\n", v3 ? "3.0" : "2.1",
              counts.value("verified").toInt(), counts.value("stillOut").toInt(),
              counts.value("added").toInt(), counts.value("closed").toInt());
  const BcfArchive after = readBcf(updated);
  EXPECT_EQ(after.versionId, v3 ? "3.0" : "2.1");  // the input's version
  std::set<std::string> afterGuids;
  for (const BcfTopic& t : after.topics) afterGuids.insert(t.guid);
  EXPECT_EQ(afterGuids, guids);  // the same topics: none lost, none duplicated
  const BcfTopic* verified = topicOf(after, walls.moved);
  const BcfTopic* open = topicOf(after, walls.removed);
  ASSERT_TRUE(verified && open);
  EXPECT_EQ(verified->guid, wallGuid);
  EXPECT_EQ(open->guid, missingGuid);
  EXPECT_EQ(verified->topicStatus, "Closed");  // as the tracker left it
  EXPECT_NE(std::find(verified->labels.begin(), verified->labels.end(), "verified"),
            verified->labels.end());
  EXPECT_TRUE(contains(commentsOf(after, wallGuid), "verified within tolerance"));
  EXPECT_EQ(open->topicStatus, "Open");
  // The tracker's own topic on the wall is not Plumb's to verify.
  EXPECT_TRUE(commentsOf(after, paint.guid).empty());
  const std::vector<std::string> history = commentsOf(after, missingGuid);
  EXPECT_TRUE(contains(history, kTrackerComment));  // the tracker's comment is kept,
  EXPECT_TRUE(contains(history, "still missing"));  // then the new figures
  EXPECT_TRUE(contains(history, "sight lines pass through"));
  expectMarkupsValid(updated, v3, dir);
  // The web readers read the archive as the tracker and Plumb left it.
  if (const std::string why = test::readersMissing(); why.empty()) {
    for (const char* script : test::kScripts) {
      const QJsonObject seen = test::readWith(script, updated, v3 ? "3.0" : "2.1", dir);
      EXPECT_TRUE(seen.value("error").isNull()) << script;
      EXPECT_EQ(std::size_t(seen.value("topics").toArray().size()), guids.size()) << script;
    }
  } else {
    std::printf("web readers skipped: %s\n", why.c_str());
  }

  // --close-verified closes the verified topic with the status the extensions name.
  const std::string closing = dir.file("closing.bcf");
  const QJsonObject closed = jsonOf(plumbOk(
      later + " --bcf-in " + first + " --bcf-out " + closing + " --close-verified --json -q", dir));
  EXPECT_EQ(closed.value("bcfUpdate").toObject().value("closed").toInt(), 1);
  EXPECT_EQ(topicOf(readBcf(closing), walls.moved)->topicStatus, "Closed");
  EXPECT_EQ(topicOf(readBcf(closing), walls.removed)->topicStatus, "Open");
}

INSTANTIATE_TEST_SUITE_P(Versions, BcfRoundTrip, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Bcf30" : "Bcf21"; });

}  // namespace
}  // namespace plumb
