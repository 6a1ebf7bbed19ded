// Model import: every shared IFC (IFC2x3 and IFC4, through web-ifc), the Gazebo DAE house,
// and clear errors for bad input.

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "TestSupport.h"
#include "desktop/import/ModelImporter.h"

namespace plumb {
namespace {

struct IfcCase {
  const char* file;
  const char* schema;
  std::size_t minSpaces;
};

class IfcImport : public ::testing::TestWithParam<IfcCase> {};

TEST_P(IfcImport, LoadsWithElementsStoreysAndSpaces) {
  const IfcCase c = GetParam();
  PLUMB_REQUIRE_SHARED(path, std::string("ifc/") + c.file);
  const Model model = importModel(path);
  EXPECT_EQ(model.format, "ifc");
  EXPECT_EQ(model.schema, c.schema);
  EXPECT_GT(model.mesh.triangles.size(), 200u);
  EXPECT_EQ(model.triangleElement.size(), model.mesh.triangles.size());
  EXPECT_GE(model.spaces.size(), c.minSpaces);
  std::set<std::string> ids;
  std::size_t withStorey = 0;
  for (const ModelElement& e : model.elements) {
    EXPECT_EQ(e.globalId.size(), 22u) << e.name;
    EXPECT_EQ(e.type.rfind("Ifc", 0), 0u) << e.type;
    ids.insert(e.globalId);
    withStorey += e.storey.empty() ? 0 : 1;
  }
  EXPECT_EQ(ids.size(), model.elements.size()) << "GlobalIds must be unique";
  EXPECT_GT(withStorey, model.elements.size() / 2);
  for (const ModelSpace& s : model.spaces) EXPECT_FALSE(s.mesh.triangles.empty()) << s.name;
  // Z up, metres: a storey is a few metres tall, a house some metres wide.
  Vec3f lo, hi;
  meshBounds(model.mesh, lo, hi);
  const Vec3f size = hi - lo;
  EXPECT_GT(size.z(), 2.5f);
  EXPECT_LT(size.z(), 40.0f);
  EXPECT_GT(size.x(), 5.0f);
  EXPECT_LT(size.x(), 200.0f);
}

INSTANTIATE_TEST_SUITE_P(SharedModels, IfcImport,
                         ::testing::Values(IfcCase{"AC11-FZK-Haus-IFC.ifc", "IFC2X3", 7},
                                           IfcCase{"AC20-FZK-Haus.ifc", "IFC4", 7},
                                           IfcCase{"AC90R1-niedriha-V2-2x3.ifc", "IFC2X3", 19},
                                           IfcCase{"IfcOpenHouse_IFC4.ifc", "IFC4", 0},
                                           IfcCase{"duplex.ifc", "IFC2X3", 21},
                                           IfcCase{"example.ifc", "IFC2X3", 0},
                                           IfcCase{"revit_quantities.ifc", "IFC2X3", 7},
                                           IfcCase{"tested_sample_project.ifc", "IFC2X3", 0}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(IfcImport, KeepsTheIfcWorldFrame) {
  PLUMB_REQUIRE_SHARED(path, "ifc/duplex.ifc");
  const Model model = importModel(path);
  Vec3f lo, hi;
  meshBounds(model.mesh, lo, hi);
  const Vec3d bimLo = model.origin + lo.cast<double>();
  // Not re-centred: duplex spans y from about -22.2 to 4.4 m in its own frame.
  EXPECT_NEAR(bimLo.y(), -22.18, 0.05);
  EXPECT_NEAR(bimLo.z(), -1.55, 0.05);
}

TEST(GazeboImport, LoadsTheDaeHouseWorld) {
  PLUMB_REQUIRE_SHARED(path, "dae/small_house.world");
  const Model model = importModel(path);
  EXPECT_EQ(model.format, "gazebo-world");
  EXPECT_GT(model.mesh.triangles.size(), 1000u);
  Vec3f lo, hi;
  meshBounds(model.mesh, lo, hi);
  const Vec3f size = hi - lo;
  // The house is about 19 x 11.4 m and 3 m tall, Z up.
  EXPECT_NEAR(size.x(), 19.0f, 1.5f);
  EXPECT_NEAR(size.y(), 11.4f, 1.5f);
  EXPECT_GT(size.z(), 2.4f);
  EXPECT_LT(size.z(), 4.0f);
  EXPECT_FALSE(model.warnings.empty()) << "the furniture models are not in the folder";
}

TEST(GazeboImport, LoadsASingleDaeFileZUp) {
  PLUMB_REQUIRE_SHARED(path, "dae/aws_HouseWallB_01_visual.DAE");
  const Model model = importModel(path);
  Vec3f lo, hi;
  meshBounds(model.mesh, lo, hi);
  EXPECT_NEAR((hi - lo).z(), 3.0f, 0.6f);
}

TEST(ImportErrors, NameTheFileAndTheProblem) {
  test::TempDir dir;
  const std::string missing = dir.file("absent.ifc");
  try {
    importModel(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
    EXPECT_EQ(e.path(), missing);
  }
  const std::string garbage = dir.file("garbage.ifc");
  std::ofstream(garbage) << "this is not an IFC file\n";
  try {
    importModel(garbage);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileUnreadable) << e.what();
    EXPECT_EQ(e.path(), garbage);
    EXPECT_FALSE(e.detail().empty());
  }
  const std::string brokenGlb = dir.file("broken.glb");
  std::ofstream(brokenGlb) << "glTF\x02\0\0\0garbage";
  try {
    importModel(brokenGlb);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileUnreadable) << e.what();
  }
  const std::string unknown = dir.file("model.xyz");
  std::ofstream(unknown) << "1 2 3\n";
  try {
    importModel(unknown);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::UnsupportedFormat);
  }
}

TEST(ImportErrors, TruncatedIfcIsRefused) {
  PLUMB_REQUIRE_SHARED(path, "ifc/revit_quantities.ifc");
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  test::TempDir dir;
  const std::string cut = dir.file("cut.ifc");
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() / 2);
  try {
    importModel(cut);
    FAIL() << "a truncated IFC was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), cut);
    EXPECT_FALSE(e.detail().empty());
  }
}

TEST(SyntheticIds, AreIfcShaped) {
  const std::string id = syntheticGlobalId("node-7");
  ASSERT_EQ(id.size(), 22u);
  EXPECT_TRUE(id[0] >= '0' && id[0] <= '3');
  EXPECT_EQ(id, syntheticGlobalId("node-7"));
  EXPECT_NE(id, syntheticGlobalId("node-8"));
}

}  // namespace
}  // namespace plumb
