#include "headset/session/SessionManifest.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"
#include "headset/common/Sha256.h"

namespace plumb {

std::string sha256OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the file");
  Sha256 hash;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    hash.update(buffer.data(), std::size_t(in.gcount()));
  }
  return Sha256::toHex(hash.finish());
}

SessionManifest writeSessionManifest(const std::string& folder, const std::string& session,
                                     const std::string& createdBy) {
  namespace fs = std::filesystem;
  SessionManifest manifest{session, createdBy, {}};
  std::vector<fs::path> paths;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && it->path().filename() != kSessionManifestName)
      paths.push_back(it->path());
  if (ec) throw Error(ErrorCode::FileNotFound, folder, ec.message());
  std::sort(paths.begin(), paths.end());
  nlohmann::json files = nlohmann::json::array();
  for (const fs::path& path : paths) {
    SessionManifestFile file{fs::relative(path, folder).generic_string(), fs::file_size(path),
                             sha256OfFile(path.string())};
    files.push_back({{"name", file.name}, {"size", file.size}, {"sha256", file.sha256}});
    manifest.files.push_back(std::move(file));
  }
  const nlohmann::json out = {{"session", session}, {"createdBy", createdBy}, {"files", files}};
  writeFileAtomically((fs::path(folder) / kSessionManifestName).string(), out.dump(1));
  return manifest;
}

SessionManifest parseSessionManifest(const std::string& bytes, const std::string& label) {
  SessionManifest manifest;
  try {
    const nlohmann::json in = nlohmann::json::parse(bytes);
    manifest.session = in.at("session").get<std::string>();
    manifest.createdBy = in.value("createdBy", "");
    for (const nlohmann::json& f : in.at("files")) {
      SessionManifestFile file{f.at("name").get<std::string>(), f.at("size").get<std::uint64_t>(),
                               f.at("sha256").get<std::string>()};
      // A name from the network: no absolute paths, no way up.
      if (file.name.empty() || file.name[0] == '/' || file.name.find("..") != std::string::npos ||
          file.name.find('\\') != std::string::npos || file.name.find(':') != std::string::npos)
        throw Error(ErrorCode::FileUnreadable, label,
                    "a file name that leaves the session: " + file.name);
      manifest.files.push_back(std::move(file));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::FileUnreadable, label,
                std::string("not a session manifest: ") + e.what());
  }
  return manifest;
}

}  // namespace plumb
