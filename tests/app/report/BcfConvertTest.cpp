// BCF from one version to the other: every official test case, 2.1 and 3.0, converted to the
// other version validates against that version's schemas, reads as the original did (titles,
// statuses, labels, dates, assignees, comments, selected elements, cameras, snapshots), and
// comes back whole when converted again. What a conversion changes it says in its notes.

#include <gtest/gtest.h>

#include <QString>
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "BcfSchemas.h"
#include "TestSupport.h"
#include "report/BcfConvert.h"
#include "report/BcfExtensions.h"

namespace plumb {
namespace {

using test::TempDir;

std::string lower(const std::string& text) {
  return QString::fromStdString(text).toLower().toStdString();
}

std::string commentsText(const BcfTopic& t) {
  std::string all;
  for (const BcfComment& c : t.comments)
    all += c.date + "|" + (c.author.empty() ? "unknown" : c.author) + "|" + c.text + "\n";
  return all;
}

/// The fields in which `converted` reads differently from `original` ("" when none). Through
/// 2.1, a field of view is held to 45 to 60 degrees; a missing author reads "unknown", and a
/// missing status or type (3.0 asks for them) "Unknown".
std::string difference(const BcfTopic& original, const BcfTopic& converted) {
  std::string d;
  const auto check = [&](bool same, const char* field) {
    if (!same) d += std::string(field) + " ";
  };
  check(lower(original.guid) == lower(converted.guid), "guid");
  check(original.title == converted.title, "title");
  check(original.description == converted.description, "description");
  const auto given = [](const std::string& value) { return value.empty() ? "Unknown" : value; };
  check(given(original.topicStatus) == converted.topicStatus, "status");
  check(given(original.topicType) == converted.topicType, "type");
  check(original.labels == converted.labels, "labels");
  check(original.creationDate == converted.creationDate, "creationDate");
  check((original.author.empty() ? "unknown" : original.author) == converted.author, "author");
  check(original.modifiedDate == converted.modifiedDate, "modifiedDate");
  check(original.assignedTo == converted.assignedTo, "assignedTo");
  check(commentsText(original) == commentsText(converted), "comments");
  check(original.ifcGuids == converted.ifcGuids, "selection");
  check(original.snapshotPng == converted.snapshotPng, "snapshot");
  check(original.camera.has_value() == converted.camera.has_value(), "camera");
  if (original.camera && converted.camera) {
    check(original.camera->viewPoint.isApprox(converted.camera->viewPoint), "viewPoint");
    check(original.camera->direction.isApprox(converted.camera->direction), "direction");
    check(original.camera->up.isApprox(converted.camera->up), "up");
    check(
        std::clamp(original.camera->fieldOfViewDeg, 45.0, 60.0) == converted.camera->fieldOfViewDeg,
        "fieldOfView");
  }
  return d;
}

const BcfTopic* byGuid(const BcfArchive& archive, const std::string& guid) {
  for (const BcfTopic& t : archive.topics)
    if (lower(t.guid) == lower(guid)) return &t;
  return nullptr;
}

void expectSameTopics(const BcfArchive& original, const BcfArchive& converted,
                      const std::string& what) {
  ASSERT_EQ(converted.topics.size(), original.topics.size()) << what;
  for (const BcfTopic& t : original.topics) {
    const BcfTopic* c = byGuid(converted, t.guid);
    ASSERT_NE(c, nullptr) << what << ": topic " << t.guid;
    EXPECT_EQ(difference(t, *c), "") << what << ": topic " << t.guid << " (" << t.title << ")";
  }
}

std::vector<std::filesystem::path> casesIn(const std::string& folder) {
  std::vector<std::filesystem::path> cases;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".bcf") cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

struct Direction {
  const char* from;
  const char* to;
  BcfVersion version, back;
};

TEST(BcfConvert, EveryOfficialCaseConvertsValidAndWholeBothWays) {
  PLUMB_REQUIRE_SHARED(bcf, "bcf");
  std::string why;
  if (!test::bcfSchemasAvailable(why)) GTEST_SKIP() << why;
  TempDir dir;
  int converted = 0;
  for (const Direction& d : {Direction{"2.1", "3.0", BcfVersion::V3_0, BcfVersion::V2_1},
                             Direction{"3.0", "2.1", BcfVersion::V2_1, BcfVersion::V3_0}}) {
    for (const std::filesystem::path& path : casesIn(bcf + "/testcases-" + d.from)) {
      const std::string what = std::string(d.from) + " " + path.filename().string();
      SCOPED_TRACE(what);
      const BcfArchive original = readBcf(path.string());
      const BcfConversion conversion = convertBcf(original, d.version, Bcf3Colouring::SchemaColour);
      const std::string out = dir.file(std::string(d.to) + "-" + path.filename().string());
      writeBcfArchive(out, conversion.archive);
      for (const std::string& f : test::bcfSchemaFailures(out, d.to, out + ".x"))
        ADD_FAILURE() << what << " as " << d.to << ": " << f;
      // A 2.1 extension schema made from 3.0's lists allows every value the topics use.
      if (d.version == BcfVersion::V2_1 && bcfExtensionsOf(original))
        for (const std::string& f : test::bcfExtensionFailures(out + ".x"))
          ADD_FAILURE() << what << " as 2.1: " << f << " fails its extension schema";
      const BcfArchive read = readBcf(out);
      EXPECT_EQ(read.versionId, d.to);
      expectSameTopics(original, read, what + " as " + d.to);
      const BcfConversion back = convertBcf(read, d.back, Bcf3Colouring::SchemaColour);
      expectSameTopics(original, back.archive, what + " and back");
      std::printf("%s -> %s: %zu topics, %zu notes\n", what.c_str(), d.to, original.topics.size(),
                  conversion.notes.size());
      for (const std::string& n : conversion.notes) std::printf("    %s\n", n.c_str());
      ++converted;
    }
  }
  EXPECT_GE(converted, 4 + 18);  // the shared folders may gain cases
}

// A document the topic refers to travels with it: beside the markup in 2.1, in documents.xml
// and documents/ in 3.0.
TEST(BcfConvert, ADocumentReferenceKeepsItsFile) {
  PLUMB_REQUIRE_SHARED(path, "bcf/testcases-3.0/Document_reference_internal.bcf");
  const BcfArchive original = readBcf(path);
  const BcfArchive v2 = convertBcf(original, BcfVersion::V2_1).archive;
  const std::string folder = original.topics.at(0).guid + "/";
  const XmlNode* topic = v2.documents.at(folder + "markup.bcf").child(QStringLiteral("Topic"));
  ASSERT_NE(topic, nullptr);
  const XmlNode* reference = topic->child(QStringLiteral("DocumentReference"));
  ASSERT_NE(reference, nullptr);
  const std::string name = reference->childText(QStringLiteral("ReferencedDocument")).toStdString();
  EXPECT_EQ(name, "ThisIsADocument.txt");
  ASSERT_EQ(v2.files.count(folder + name), 1u);
  const std::string bytes = original.files.at("documents/b1d1b7f0-60b9-457d-ad12-16e0fb997bc5");
  EXPECT_EQ(v2.files.at(folder + name), bytes);
  const BcfArchive v3 = convertBcf(v2, BcfVersion::V3_0).archive;
  const XmlNode& list = v3.documents.at("documents.xml");
  const XmlNode* document =
      list.child(QStringLiteral("Documents"))->child(QStringLiteral("Document"));
  ASSERT_NE(document, nullptr);
  EXPECT_EQ(document->childText(QStringLiteral("Filename")).toStdString(), name);
  const std::string guid = document->attribute(QStringLiteral("Guid")).toStdString();
  EXPECT_EQ(v3.files.at("documents/" + guid), bytes);
  const XmlNode* back = v3.documents.at(folder + "markup.bcf").child(QStringLiteral("Topic"));
  EXPECT_EQ(back->child(QStringLiteral("DocumentReferences"))
                ->child(QStringLiteral("DocumentReference"))
                ->childText(QStringLiteral("DocumentGuid"))
                .toStdString(),
            guid);
}

// 3.0 colours only when asked, as Plumb's own 3.0 archives (the web readers fail on them), and
// says so; the elements stay selected.
TEST(BcfConvert, ColoursGoTo3OnlyWhenAsked) {
  PLUMB_REQUIRE_SHARED(path, "bcf/testcases-2.1/MaximumInformation.bcf");
  const BcfArchive original = readBcf(path);
  for (const Bcf3Colouring colouring :
       {Bcf3Colouring::SelectionOnly, Bcf3Colouring::SchemaColour}) {
    const BcfConversion c = convertBcf(original, BcfVersion::V3_0, colouring);
    int coloured = 0, viewpoints = 0;
    for (const auto& [name, doc] : c.archive.documents) {
      if (!test::endsWith(name, ".bcfv")) continue;
      ++viewpoints;
      if (const XmlNode* colours =
              doc.child(QStringLiteral("Components"))->child(QStringLiteral("Coloring"))) {
        ++coloured;
        EXPECT_NE(colours->child(QStringLiteral("Color"))->child(QStringLiteral("Components")),
                  nullptr);
      }
    }
    ASSERT_GT(viewpoints, 0);
    const bool asked = colouring == Bcf3Colouring::SchemaColour;
    EXPECT_EQ(coloured, asked ? 3 : 0);
    const bool said = std::any_of(c.notes.begin(), c.notes.end(), [](const std::string& n) {
      return n.find("without their colours") != std::string::npos;
    });
    EXPECT_EQ(said, !asked);
    for (const BcfTopic& t : c.archive.topics)
      EXPECT_EQ(t.ifcGuids, byGuid(original, t.guid)->ifcGuids) << t.guid;
  }
}

}  // namespace
}  // namespace plumb
