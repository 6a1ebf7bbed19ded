// BCF both ways (plumb review --bcf-in): a review finds a wall built 5 cm off and a missing
// element; a coordinator's tracker closes the first topic and comments on the second, as the
// official test cases write such edits; a later session has the wall fixed; Plumb's review of it
// marks the wall verified, keeps the missing element open with its new figures, keeps every GUID
// and the tracker's edits, and writes an archive the schemas accept. In BCF 2.1 and 3.0.

#include <gtest/gtest.h>

#include <QDateTime>
#include <QJsonObject>
#include <filesystem>
#include <set>

#include "BcfSchemas.h"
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
  const std::vector<const XmlNode*> nodes =
      bcfMarkupComments(archive.documents.at(guid + "/markup.bcf"));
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

// What a tracker does, in the form of the official test cases: closes a topic, or comments on
// one (a Comment with Date, Author and Comment).
// A date `minutes` after now (Plumb's topics are created now).
QString minutesFromNow(int minutes) {
  return QDateTime::currentDateTimeUtc().addSecs(60LL * minutes).toString(Qt::ISODate);
}

void closeAsATracker(BcfArchive& archive, const std::string& guid, const QString& modified = {}) {
  XmlNode& topic = topicNode(archive, guid);
  topic.setAttribute(QStringLiteral("TopicStatus"), QStringLiteral("Closed"));
  if (modified.isEmpty()) return;
  auto at = std::find_if(topic.children.begin(), topic.children.end(), [](const XmlNode& c) {
    return c.name == QLatin1String("CreationAuthor");
  });
  topic.children.insert(at + 1, XmlNode(QStringLiteral("ModifiedDate"), modified));
}

void commentAsATracker(BcfArchive& archive, const std::string& guid, bool v3,
                       const char* text = kTrackerComment,
                       const QString& date = QStringLiteral("2026-12-19T09:00:00Z")) {
  XmlNode comment(QStringLiteral("Comment"));
  comment.setAttribute(QStringLiteral("Guid"), QString::fromStdString(stableUuid(text)));
  comment.add(QStringLiteral("Date"), date);
  comment.add(QStringLiteral("Author"), QStringLiteral("coordinator@example.com"));
  comment.add(QStringLiteral("Comment"), QLatin1String(text));
  if (v3) {
    XmlNode& topic = topicNode(archive, guid);
    auto at = std::find_if(topic.children.begin(), topic.children.end(),
                           [](const XmlNode& c) { return c.name == QLatin1String("Viewpoints"); });
    XmlNode* comments = nullptr;
    for (XmlNode& c : topic.children)
      if (c.name == QLatin1String("Comments")) comments = &c;
    if (comments == nullptr)
      comments = &*topic.children.insert(at, XmlNode(QStringLiteral("Comments")));
    comments->children.push_back(comment);
  } else {
    XmlNode& markup = archive.documents.at(guid + "/markup.bcf");
    auto at = std::find_if(markup.children.begin(), markup.children.end(),
                           [](const XmlNode& c) { return c.name == QLatin1String("Viewpoints"); });
    markup.children.insert(at, comment);
  }
}

// A tracker's own topic on the wall, about something else.
BcfTopic paintTheWall(const std::string& wall) {
  BcfTopic paint;
  paint.guid = stableUuid("tracker topic");
  paint.viewpointGuid = stableUuid("tracker topic viewpoint");
  paint.title = "Paint the wall white";
  paint.topicType = "Issue";
  paint.topicStatus = "Open";
  paint.author = "coordinator@example.com";
  paint.creationDate = "2026-12-19T09:05:00Z";
  paint.ifcGuids = {wall};
  paint.camera = BcfCamera{};
  return paint;
}

// What the first review and the tracker left: the topics, the wall's and the missing one's.
struct Before {
  std::string wall, missing, paint;  ///< Topic GUIDs.
  std::string moved, removed;        ///< Element GlobalIds.
  std::set<std::string> guids;
};

std::set<std::string> lowerGuids(const BcfArchive& archive) {
  std::set<std::string> guids;
  for (const BcfTopic& t : archive.topics)
    guids.insert(QString::fromStdString(t.guid).toLower().toStdString());
  return guids;
}

// The update of the tracker's archive with the later review: the wall verified (and still
// closed, as the tracker left it), the missing element open with the tracker's comment and the
// new figures, the tracker's own topic untouched, every topic kept and none added.
void expectBroughtUpToDate(const BcfArchive& after, const Before& b) {
  EXPECT_EQ(lowerGuids(after), b.guids);  // the same topics: none lost, none duplicated
  const BcfTopic* verified = topicOf(after, b.moved);
  const BcfTopic* open = topicOf(after, b.removed);
  ASSERT_TRUE(verified && open);
  EXPECT_EQ(verified->guid, b.wall);
  EXPECT_EQ(open->guid, b.missing);
  EXPECT_EQ(verified->topicStatus, "Closed");  // as the tracker left it
  EXPECT_NE(std::find(verified->labels.begin(), verified->labels.end(), "verified"),
            verified->labels.end());
  EXPECT_TRUE(contains(commentsOf(after, b.wall), "verified within tolerance"));
  EXPECT_EQ(open->topicStatus, "Open");
  // The tracker's own topic on the wall is not Plumb's to verify.
  EXPECT_TRUE(commentsOf(after, b.paint).empty());
  const std::vector<std::string> history = commentsOf(after, b.missing);
  EXPECT_TRUE(contains(history, kTrackerComment));  // the tracker's comment is kept,
  EXPECT_TRUE(contains(history, "still missing"));  // then the new figures
  EXPECT_TRUE(contains(history, "sight lines pass through"));
}

// Both web readers read `archive`, every topic.
void expectReadersRead(const std::string& archive, bool v3, std::size_t topics,
                       const test::TempDir& dir) {
  if (const std::string why = test::readersMissing(); !why.empty()) {
    std::printf("web readers skipped: %s\n", why.c_str());
    return;
  }
  for (const char* script : test::kScripts) {
    const QJsonObject seen = test::readWith(script, archive, v3 ? "3.0" : "2.1", dir);
    EXPECT_TRUE(seen.value("error").isNull()) << script << " on " << archive;
    EXPECT_EQ(std::size_t(seen.value("topics").toArray().size()), topics) << script;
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
  Before before{wall->guid, missing->guid, {}, walls.moved, walls.removed, lowerGuids(archive)};

  // 2. The tracker closes the wall's topic and comments on the missing element's, and adds a
  //    topic of its own on the same wall.
  const BcfArchive unedited = archive;
  closeAsATracker(archive, before.wall);
  commentAsATracker(archive, before.missing, v3);
  const BcfTopic paint = paintTheWall(walls.moved);
  addBcfTopic(archive, BcfProject{}, paint, v3 ? BcfVersion::V3_0 : BcfVersion::V2_1);
  before.paint = paint.guid;
  before.guids.insert(paint.guid);
  const std::string edited = dir.file("edited.bcf");
  writeBcfArchive(edited, archive);

  // 3. and 4. A later session has the wall fixed; its review brings the archive up to date,
  //    in the archive's version (--bcf-out) and in the other (--bcf or --bcf3).
  test::writeChanges(dir.file("later.json"), walls, true);
  const std::string later = simulate("later", dir.file("later.json"));
  const std::string updated = dir.file("updated.bcf"), other = dir.file("other-version.bcf");
  const QJsonObject summary =
      jsonOf(plumbOk(later + " --bcf-in " + edited + " --bcf-out " + updated +
                         (v3 ? " --bcf " : " --bcf3 ") + other + " --json -q",
                     dir));
  const QJsonObject counts = summary.value("bcfUpdate").toObject();
  std::printf("BCF %s: %d verified, %d still out, %d added, %d closed\n", v3 ? "3.0" : "2.1",
              counts.value("verified").toInt(), counts.value("stillOut").toInt(),
              counts.value("added").toInt(), counts.value("closed").toInt());
  const BcfArchive after = readBcf(updated);
  EXPECT_EQ(after.versionId, v3 ? "3.0" : "2.1");  // the input's version
  expectBroughtUpToDate(after, before);
  expectMarkupsValid(updated, v3, dir);
  expectReadersRead(updated, v3, before.guids.size(), dir);
  // The same update in the other version: valid against its schemas, read by both readers.
  const BcfArchive converted = readBcf(other);
  EXPECT_EQ(converted.versionId, v3 ? "2.1" : "3.0");
  expectBroughtUpToDate(converted, before);
  std::string why;
  if (test::bcfSchemasAvailable(why)) {
    for (const std::string& f : test::bcfSchemaFailures(other, v3 ? "2.1" : "3.0", other + ".x"))
      ADD_FAILURE() << "the update in the other version: " << f;
  }
  expectReadersRead(other, !v3, before.guids.size(), dir);

  // The tracker's edits in two archives of a folder (two people's copies), merged: one closed
  // the wall's topic (later than the other copy changed it) and commented on the missing
  // element's; the other commented on it later, and added its own topic.
  const std::string folder = dir.file("tracker-exports");
  std::filesystem::create_directories(folder);
  BcfArchive closedCopy = unedited, commentedCopy = unedited;
  const char* const onOrder = "Site: the duct is on order.";
  closeAsATracker(closedCopy, before.wall, minutesFromNow(3));
  commentAsATracker(closedCopy, before.missing, v3, onOrder, minutesFromNow(1));
  commentAsATracker(commentedCopy, before.missing, v3, kTrackerComment, minutesFromNow(2));
  addBcfTopic(commentedCopy, BcfProject{}, paint, v3 ? BcfVersion::V3_0 : BcfVersion::V2_1);
  writeBcfArchive(folder + "/a-commented.bcf", commentedCopy);
  writeBcfArchive(folder + "/b-closed.bcf", closedCopy);
  const std::string merged = dir.file("merged.bcf");
  const QJsonObject fromFolder =
      jsonOf(plumbOk(later + " --bcf-in " + folder + " --bcf-out " + merged + " --json -q", dir));
  EXPECT_EQ(fromFolder.value("bcfUpdate").toObject().value("inputs").toArray().size(), 2);
  EXPECT_EQ(fromFolder.value("bcfUpdate").toObject().value("topicsInSeveral").toInt(),
            int(before.guids.size()) - 1);  // all but the tracker's own
  const BcfArchive mergedArchive = readBcf(merged);
  expectBroughtUpToDate(mergedArchive, before);
  const std::vector<std::string> mergedHistory = commentsOf(mergedArchive, before.missing);
  ASSERT_GE(mergedHistory.size(), 3u);  // both people's comments in date order, then Plumb's
  EXPECT_EQ(mergedHistory[0], onOrder);
  EXPECT_EQ(mergedHistory[1], kTrackerComment);
  expectMarkupsValid(merged, v3, dir);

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
