// Packs that lie: the reader refuses, naming the array, a pack whose coordinates are not finite
// or absurdly far, and a pack whose arrays share bytes (which could make a tiny pack ask for
// gigabytes). The content hash is easy to recompute, so these are checked with and without it.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "SamplePack.h"
#include "TestSupport.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

// The error reading `bytes` (with or without the content hash), or "" when it was accepted.
std::string refusal(const std::string& bytes, bool verifyHash = true) {
  try {
    readPackBytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                  "lie.plumbpack", verifyHash);
    return {};
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), "lie.plumbpack");
    EXPECT_EQ(e.code(), ErrorCode::Corrupt);
    return e.what();
  }
}

TEST(PackLies, CoordinatesThatAreNotFiniteAreRefusedNamingTheArray) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  struct Lie {
    const char* array;
    float value;
  };
  for (const Lie& lie : {Lie{"points", nan}, Lie{"points", inf}, Lie{"points", 3e38f},
                         Lie{"normals", nan}, Lie{"probes", -inf}, Lie{"probes", 3e38f}}) {
    Pack pack = samplePack();
    PackWorkspace& ws = pack.workspaces[1];
    const std::string array = lie.array;
    if (array == "points") ws.levels[0].points[3].y() = lie.value;
    if (array == "normals") ws.levels[2].normals[0].x() = lie.value;
    if (array == "probes") ws.probes[2].z() = lie.value;
    const std::string said = refusal(bytesOf(pack));  // a correct hash: the writer made it
    EXPECT_NE(said.find("array '" + array + "'"), std::string::npos)
        << lie.array << " " << lie.value << ": " << said;
  }
  EXPECT_EQ(refusal(bytesOf(samplePack())), "");  // the honest pack still reads
}

// The pack with its manifest edited by `edit`, the manifest padded to its old length (so that
// every array stays where it is), read without the hash (an attacker recomputes it).
std::string withManifest(const std::string& bytes,
                         const std::function<void(nlohmann::json&)>& edit) {
  constexpr std::size_t kHeader = 64;
  std::uint64_t size = 0;
  for (int k = 7; k >= 0; --k) size = (size << 8) | std::uint8_t(bytes[kHeader + std::size_t(k)]);
  nlohmann::json manifest = nlohmann::json::parse(bytes.substr(kHeader + 8, size));
  edit(manifest);
  std::string text = manifest.dump();
  EXPECT_LE(text.size(), size);
  text.resize(size, ' ');
  std::string out = bytes;
  out.replace(kHeader + 8, size, text);
  return out;
}

TEST(PackLies, ArraysThatShareBytesAreRefused) {
  const std::string bytes = bytesOf(samplePack());
  EXPECT_EQ(refusal(withManifest(bytes, [](nlohmann::json&) {}), false), "");  // padding is fine
  // Every workspace's base points at the first workspace's: the amplification a 500 KB pack
  // used to ask 1.5 GB with.
  const std::string shared = withManifest(bytes, [](nlohmann::json& m) {
    const auto first = m["workspaces"][0]["levels"]["base"]["points"];
    for (auto& w : m["workspaces"]) w["levels"]["base"]["points"] = first;
  });
  const std::string said = refusal(shared, false);
  EXPECT_NE(said.find("overlaps"), std::string::npos) << said;
  // An array laid over the manifest.
  const std::string overManifest =
      withManifest(bytes, [](nlohmann::json& m) { m["workspaces"][0]["probes"]["offset"] = 8; });
  EXPECT_NE(refusal(overManifest, false).find("overlaps"), std::string::npos);
  // Normals read from the points' bytes of the same level.
  const std::string normalsOnPoints = withManifest(bytes, [](nlohmann::json& m) {
    auto& fine = m["workspaces"][2]["levels"]["fine"];
    fine["normals"] = fine["points"];
  });
  EXPECT_NE(refusal(normalsOnPoints, false).find("overlaps"), std::string::npos);
}

}  // namespace
}  // namespace plumb
