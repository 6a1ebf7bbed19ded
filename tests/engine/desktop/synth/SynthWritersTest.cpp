#include "desktop/synth/GlbWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "desktop/synth/BuildingSynth.h"
#include "desktop/synth/TruthWriter.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const SynthBuilding& defaultApartment() {
  static const SynthBuilding building = synthesizeBuilding(SynthOptions{});
  return building;
}

using test::readFile;

using test::TempDir;

std::uint32_t u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | std::uint8_t(s[at + std::size_t(k)]);
  return v;
}

struct Glb {
  nlohmann::json gltf;
  std::string bin;  ///< Empty when there is no BIN chunk.
};

/// Checks the GLB container (header, chunk types, lengths, 4-byte padding) and splits it.
Glb parseGlb(const std::string& glb) {
  Glb out;
  if (glb.size() < 20) {
    ADD_FAILURE() << "too short";
    return out;
  }
  EXPECT_EQ(u32(glb, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(u32(glb, 4), 2u);
  EXPECT_EQ(u32(glb, 8), glb.size());
  const std::uint32_t jsonLength = u32(glb, 12);
  EXPECT_EQ(u32(glb, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(jsonLength % 4, 0u);
  const std::size_t binAt = 20 + std::size_t(jsonLength);
  if (binAt > glb.size()) {
    ADD_FAILURE() << "JSON chunk longer than the file";
    return out;
  }
  const std::string json = glb.substr(20, jsonLength);
  EXPECT_EQ(json.find_first_not_of(' ', json.find_last_of('}') + 1), std::string::npos)
      << "JSON chunk padded with something else than spaces";
  out.gltf = nlohmann::json::parse(json);
  if (binAt == glb.size()) return out;
  if (binAt + 8 > glb.size()) {
    ADD_FAILURE() << "truncated BIN chunk header";
    return out;
  }
  const std::uint32_t binLength = u32(glb, binAt);
  EXPECT_EQ(u32(glb, binAt + 4), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(binLength % 4, 0u);
  EXPECT_EQ(binAt + 8 + binLength, glb.size());
  out.bin = glb.substr(binAt + 8, binLength);
  return out;
}

TEST(GlbWriter, WritesAValidGlbWithEveryTriangle) {
  const TempDir dir;
  const SynthBuilding& b = defaultApartment();
  const fs::path path = dir.path() / "apartment.glb";
  writeGlb(b.model, path.string());
  const Glb parsed = parseGlb(readFile(path));
  const nlohmann::json& gltf = parsed.gltf;
  const std::string& bin = parsed.bin;
  ASSERT_FALSE(bin.empty());
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  EXPECT_EQ(gltf["asset"]["generator"], "Plumb");
  EXPECT_LE(gltf["buffers"][0]["byteLength"].get<std::size_t>(), bin.size());

  const auto& nodes = gltf["nodes"];
  const auto& root = nodes[gltf["scenes"][0]["nodes"][0].get<std::size_t>()];
  EXPECT_EQ(root["name"], "Plumb model");
  ASSERT_EQ(root["children"].size(), 1u);
  const auto& storey = nodes[root["children"][0].get<std::size_t>()];
  EXPECT_EQ(storey["name"], "IfcBuildingStorey/Level 0");

  auto floats = [&](const nlohmann::json& accessor) {
    const auto& view = gltf["bufferViews"][accessor["bufferView"].get<std::size_t>()];
    const std::size_t at =
        view["byteOffset"].get<std::size_t>() + accessor["byteOffset"].get<std::size_t>();
    std::vector<float> v(accessor["count"].get<std::size_t>() * 3);
    std::memcpy(v.data(), bin.data() + at, v.size() * 4);
    return v;
  };
  std::size_t elementTriangles = 0, spaces = 0, negative = 0;
  for (const auto& child : storey["children"]) {
    const auto& node = nodes[child.get<std::size_t>()];
    const std::string name = node["name"];
    EXPECT_EQ(std::count(name.begin(), name.end(), '/'), name.rfind("IfcSpace/", 0) == 0 ? 3 : 2)
        << name;
    EXPECT_EQ(name.substr(name.rfind('/') + 1), node["extras"]["globalId"]);
    const auto& primitive = gltf["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0];
    const auto& position =
        gltf["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()];
    const auto& index = gltf["accessors"][primitive["indices"].get<std::size_t>()];
    EXPECT_EQ(index["componentType"], 5125);
    ASSERT_TRUE(position.contains("min") && position.contains("max"));
    const std::vector<float> p = floats(position);
    const auto& view = gltf["bufferViews"][index["bufferView"].get<std::size_t>()];
    const std::size_t at =
        view["byteOffset"].get<std::size_t>() + index["byteOffset"].get<std::size_t>();
    const std::size_t count = index["count"].get<std::size_t>();
    double volume = 0;
    for (std::size_t t = 0; t < count; t += 3) {
      Vector3d v[3];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = u32(bin, at + 4 * (t + std::size_t(k)));
        v[k] = Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        EXPECT_GE(p[3 * i + 1], position["min"][1].get<float>());
        EXPECT_LE(p[3 * i + 1], position["max"][1].get<float>());
      }
      volume += v[0].dot(v[1].cross(v[2])) / 6.0;
    }
    if (volume <= 0) ++negative;
    if (node["extras"]["ifcType"] == "IfcSpace") {
      ++spaces;
    } else {
      elementTriangles += count / 3;
    }
  }
  EXPECT_EQ(negative, 0u);
  EXPECT_EQ(elementTriangles, b.model.mesh.triangles.size());
  EXPECT_EQ(spaces, b.model.spaces.size());
}

TEST(GlbWriter, ReportsWriteFailures) {
  const TempDir dir;
  const fs::path path = dir.path() / "missing-folder" / "x.glb";
  try {
    writeGlb(defaultApartment().model, path.string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::WriteFailed);
    EXPECT_EQ(e.path(), path.string());
  }
}

TEST(GlbWriter, PutsTheOriginIntoTheRootAndHandlesEmptyModels) {
  const TempDir dir;
  ModelBuilder builder;
  const std::uint32_t e = builder.addElement({"0123456789ABCDEFGHIJKL", "IfcWall", "Far/away", ""});
  builder.addTriangles(e, {{5000, 2000, 10}, {5001, 2000, 10}, {5000, 2001, 10}}, {0, 1, 2});
  const Model far = builder.build("far.ifc", "ifc");
  ASSERT_FALSE(far.origin.isZero());
  const fs::path path = dir.path() / "far.glb";
  writeGlb(far, path.string());
  const Glb parsed = parseGlb(readFile(path));
  const auto& root = parsed.gltf["nodes"][0];
  ASSERT_TRUE(root.contains("translation"));
  EXPECT_DOUBLE_EQ(root["translation"][0].get<double>(), far.origin.x());
  EXPECT_DOUBLE_EQ(root["translation"][1].get<double>(), far.origin.z());
  EXPECT_DOUBLE_EQ(root["translation"][2].get<double>(), -far.origin.y());
  ASSERT_EQ(root["children"].size(), 1u);  // No storey: the element hangs under the root.
  EXPECT_EQ(parsed.gltf["nodes"][root["children"][0].get<std::size_t>()]["name"],
            "IfcWall/Far-away/0123456789ABCDEFGHIJKL");
  EXPECT_EQ(parsed.bin.size(), 3 * 12 + 3 * 4u);

  writeGlb(Model{}, path.string());
  const Glb empty = parseGlb(readFile(path));
  EXPECT_TRUE(empty.bin.empty());
  EXPECT_EQ(empty.gltf["nodes"].size(), 1u);
  EXPECT_FALSE(empty.gltf.contains("buffers"));
}

TEST(TruthWriter, WritesRoomsElementsAndGenerator) {
  const TempDir dir;
  const SynthBuilding& b = defaultApartment();
  const fs::path path = dir.path() / "truth.json";
  writeTruthJson(b, path.string());
  const nlohmann::json truth = nlohmann::json::parse(readFile(path));
  EXPECT_EQ(truth["generator"]["kind"], "apartment");
  EXPECT_EQ(truth["generator"]["rooms"], 94);
  EXPECT_EQ(truth["generator"]["seed"], 1);
  ASSERT_EQ(truth["rooms"].size(), 94u);
  const auto& room = truth["rooms"][5];
  EXPECT_EQ(room["id"], b.rooms[5].id);
  EXPECT_EQ(room["name"], b.rooms[5].name);
  EXPECT_EQ(room["floor"], 0.0);
  EXPECT_NEAR(room["ceiling"].get<double>(), 2.7, 1e-12);
  ASSERT_EQ(room["footprint"].size(), 4u);
  EXPECT_NEAR(room["footprint"][2][0].get<double>(), b.rooms[5].footprint[2].x(), 1e-9);
  ASSERT_EQ(truth["elements"].size(), b.model.elements.size());
  for (const auto& e : truth["elements"]) {
    for (const char* key : {"globalId", "type", "name", "storey"}) EXPECT_TRUE(e[key].is_string());
    ASSERT_EQ(e["min"].size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_LE(e["min"][k].get<double>(), e["max"][k].get<double>());
  }
}

}  // namespace
}  // namespace plumb
