// BCF reading and writing: the official BCF 2.1 test cases read back without loss after being
// written out again, Plumb's own archives (2.1 and 3.0) validate against the official XSDs, and
// damaged archives are refused with the file named.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "TestSupport.h"
#include "headset/common/Error.h"
#include "report/Bcf.h"
#include "report/Zip.h"

namespace plumb {
namespace {

using test::TempDir;

/// The fields in which two topics differ ("" when none).
std::string topicDifference(const BcfTopic& a, const BcfTopic& b) {
  std::string d;
  const auto check = [&](bool same, const char* field) {
    if (!same) d += std::string(field) + " ";
  };
  check(a.guid == b.guid, "guid");
  check(a.title == b.title, "title");
  check(a.description == b.description, "description");
  check(a.topicType == b.topicType, "topicType");
  check(a.topicStatus == b.topicStatus, "topicStatus");
  check(a.author == b.author, "author");
  check(a.creationDate == b.creationDate, "creationDate");
  check(a.labels == b.labels, "labels");
  check(a.ifcGuids == b.ifcGuids, "ifcGuids");
  check(a.snapshotPng == b.snapshotPng, "snapshot");
  check(a.camera.has_value() == b.camera.has_value(), "camera");
  if (a.camera && b.camera) {
    check(a.camera->viewPoint.isApprox(b.camera->viewPoint), "viewPoint");
    check(a.camera->direction.isApprox(b.camera->direction), "direction");
    check(a.camera->fieldOfViewDeg == b.camera->fieldOfViewDeg, "fieldOfView");
  }
  return d;
}

TEST(Bcf, OfficialTestCasesReadBackWithoutLoss) {
  PLUMB_REQUIRE_SHARED(folder, "bcf/testcases-2.1");
  TempDir dir;
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".bcf") continue;
    ++cases;
    const BcfArchive original = readBcf(entry.path().string());
    EXPECT_EQ(original.versionId, "2.1") << entry.path();
    EXPECT_FALSE(original.topics.empty()) << entry.path();
    const std::string copy = dir.file(entry.path().filename().string());
    writeBcfArchive(copy, original);
    const BcfArchive again = readBcf(copy);
    EXPECT_EQ(again.folders, original.folders) << entry.path();
    EXPECT_EQ(again.files, original.files) << entry.path();  // snapshots, schemas, models
    ASSERT_EQ(again.documents.size(), original.documents.size()) << entry.path();
    for (const auto& [name, doc] : original.documents)
      EXPECT_TRUE(again.documents.at(name) == doc) << entry.path() << "!" << name;
    ASSERT_EQ(again.topics.size(), original.topics.size());
    for (std::size_t k = 0; k < again.topics.size(); ++k)
      EXPECT_EQ(topicDifference(again.topics[k], original.topics[k]), "")
          << entry.path() << " topic " << k;
  }
  // Every case in the folder is read back; the three this test was written with are among them
  // (the shared folder may gain cases).
  EXPECT_GE(cases, 3);
  for (const char* known :
       {"MinimumInformation.bcf", "MaximumInformation.bcf", "ComponentSelection.bcf"})
    EXPECT_TRUE(std::filesystem::exists(folder + "/" + known)) << known;
  // What the typed reading found in the richest case.
  const BcfArchive max = readBcf(folder + "/MaximumInformation.bcf");
  const BcfTopic* maximum = nullptr;
  for (const BcfTopic& t : max.topics)
    if (t.title == "Maximum Content") maximum = &t;
  ASSERT_NE(maximum, nullptr);
  EXPECT_EQ(maximum->topicType, "Structural");
  EXPECT_EQ(maximum->author, "dangl@iabi.eu");
  EXPECT_EQ(maximum->labels, (std::vector<std::string>{"Structural", "IT Development"}));
  ASSERT_TRUE(maximum->camera.has_value());
  EXPECT_FALSE(maximum->snapshotPng.empty());
}

TEST(Bcf, ProcoreProfileNamesWhatIsMissing) {
  PLUMB_REQUIRE_SHARED(minimum, "bcf/testcases-2.1/MinimumInformation.bcf");
  const std::vector<std::string> problems = procoreProblems(readBcf(minimum));
  std::string all;
  for (const std::string& p : problems) all += p + "\n";
  EXPECT_NE(all.find("no snapshot or viewpoint"), std::string::npos) << all;
  EXPECT_NE(all.find("no linked element"), std::string::npos) << all;
}

BcfTopic sampleTopic(int k) {
  BcfTopic t;
  t.guid = stableUuid("sample topic " + std::to_string(k));
  t.viewpointGuid = stableUuid("sample viewpoint " + std::to_string(k));
  t.title = "Wall off by 31 mm";
  t.description = "Position deviation 31.0 mm (tolerance +-16 mm).\nSecond line & <markup>.";
  t.topicType = "Fault";
  t.topicStatus = "Open";
  t.author = "coordinator@example.com";
  t.creationDate = "2026-12-16T12:00:00Z";
  t.labels = {"Plumb", "out of tolerance"};
  t.ifcGuids = {"1bbtJe6h7U1NSzZ4cpyREP"};
  BcfCamera c;
  c.viewPoint = Vec3d(1012.5, -20.25, 1.6);
  c.direction = Vec3d(1, 1, -0.2).normalized();
  c.up = Vec3d::UnitZ();
  t.camera = c;
  t.snapshotPng = std::string("\x89PNG\r\n\x1a\n", 8) + "not a real image, bytes only";
  return t;
}

void expectValid(const std::string& xsdFolder, const std::string& extracted,
                 const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [file, schema] : files) {
    const std::string command = "xmllint --noout --schema '" + xsdFolder + "/" + schema + "' '" +
                                extracted + "/" + file + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << file << " does not validate against " << schema;
  }
}

TEST(Bcf, PlumbArchivesValidateAgainstTheOfficialSchemas) {
  PLUMB_REQUIRE_SHARED(schemas, "bcf");
  if (std::system("command -v xmllint > /dev/null 2>&1") != 0 ||
      std::system("command -v unzip > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xmllint or unzip not installed (tools/setup.sh installs them)";
  TempDir dir;
  const std::vector<BcfTopic> topics = {sampleTopic(1), sampleTopic(2)};
  BcfProject project{stableUuid("sample project"), "Sample site", "model.ifc"};
  struct Form {
    BcfVersion version;
    Bcf3Colouring colouring;
    const char* name;
  };
  for (const Form& form : {Form{BcfVersion::V2_1, Bcf3Colouring::SelectionOnly, "2.1"},
                           Form{BcfVersion::V3_0, Bcf3Colouring::SelectionOnly, "3.0"},
                           Form{BcfVersion::V3_0, Bcf3Colouring::SchemaColour, "3.0-colour"}}) {
    SCOPED_TRACE(form.name);
    const BcfVersion version = form.version;
    const bool v3 = version == BcfVersion::V3_0;
    const std::string path = dir.file(std::string("issues-") + form.name + ".bcf");
    writeBcf(path, project, topics, version, form.colouring);
    const std::string extracted = dir.file(std::string("x-") + form.name);
    ASSERT_EQ(std::system(("mkdir -p '" + extracted + "' && cd '" + extracted + "' && unzip -q '" +
                           path + "'")
                              .c_str()),
              0);
    std::vector<std::pair<std::string, std::string>> files = {{"bcf.version", "version.xsd"},
                                                              {"project.bcfp", "project.xsd"}};
    if (v3) files.emplace_back("extensions.xml", "extensions.xsd");
    for (const BcfTopic& t : topics) {
      files.emplace_back(t.guid + "/markup.bcf", "markup.xsd");
      files.emplace_back(t.guid + "/viewpoint.bcfv", "visinfo.xsd");
    }
    expectValid(schemas + (v3 ? "/3.0" : "/2.1"), extracted, files);
    // 2.1 colours its elements; 3.0 only when asked (the web readers fail on 3.0 colours).
    const bool coloured = !v3 || form.colouring == Bcf3Colouring::SchemaColour;
    const BcfArchive written = readBcf(path);
    const XmlNode& viewpoint = written.documents.at(topics[0].guid + "/viewpoint.bcfv");
    EXPECT_EQ(
        viewpoint.child(QStringLiteral("Components"))->child(QStringLiteral("Coloring")) != nullptr,
        coloured);
    // Folders are entries of their own, with "/" separators.
    bool folderEntry = false;
    for (const ZipEntry& e : readZip(path))
      folderEntry = folderEntry || e.name == topics[0].guid + "/";
    EXPECT_TRUE(folderEntry);
    const BcfArchive back = readBcf(path);
    EXPECT_EQ(back.versionId, v3 ? "3.0" : "2.1");
    ASSERT_EQ(back.topics.size(), topics.size());
    for (const BcfTopic& written : topics) {  // read back in folder order
      const auto read = std::find_if(back.topics.begin(), back.topics.end(),
                                     [&](const BcfTopic& t) { return t.guid == written.guid; });
      ASSERT_NE(read, back.topics.end()) << written.guid;
      EXPECT_EQ(topicDifference(*read, written), "") << written.guid;
    }
    const std::vector<std::string> problems = procoreProblems(back);
    if (v3) {
      EXPECT_EQ(problems.size(), 1u);  // Procore reads 2.1 only
    } else {
      EXPECT_TRUE(problems.empty()) << problems.front();
    }
  }
}

TEST(Bcf, DamagedArchivesAreRefusedWithTheFileNamed) {
  TempDir dir;
  const std::string path = dir.file("issues.bcf");
  writeBcf(path, {stableUuid("p"), "Site", ""}, {sampleTopic(1)}, BcfVersion::V2_1);
  const std::string bytes = test::readFile(path);
  const std::string cut = dir.file("cut.bcf");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    readBcf(cut);
    FAIL() << "a cut archive was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), cut);
  }
  const std::string notZip = dir.file("text.bcf");
  std::ofstream(notZip) << "not a zip at all";
  EXPECT_THROW(readBcf(notZip), Error);
  EXPECT_THROW(readBcf(dir.file("absent.bcf")), Error);
  // A zip without bcf.version is not BCF.
  const std::string other = dir.file("other.bcf");
  writeZipAtomically(other, {{"readme.txt", "hello"}});
  try {
    readBcf(other);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bcf.version"), std::string::npos);
  }
}

}  // namespace
}  // namespace plumb
