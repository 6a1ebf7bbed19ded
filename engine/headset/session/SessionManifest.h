#pragma once
// The manifest a headset writes last into a finished session folder: every file with its size
// and SHA-256. A session without one is still being recorded (or was cut short); a copy is
// verified against it file by file.

#include <cstdint>
#include <string>
#include <vector>

namespace plumb {

constexpr const char* kSessionManifestName = "plumb-manifest.json";

struct SessionManifestFile {
  std::string name;  ///< Relative to the session folder, '/'-separated.
  std::uint64_t size = 0;
  std::string sha256;  ///< Hex.
};

struct SessionManifest {
  std::string session;
  std::string createdBy;
  std::vector<SessionManifestFile> files;
};

/// Lists and hashes every file under `folder` (but the manifest) and writes the manifest there
/// atomically. Throws Error(WriteFailed / FileNotFound) naming the file.
SessionManifest writeSessionManifest(const std::string& folder, const std::string& session,
                                     const std::string& createdBy);

/// Parses a manifest's bytes; throws Error(FileUnreadable, label) when they are not one.
SessionManifest parseSessionManifest(const std::string& bytes, const std::string& label);

/// Hex SHA-256 of a file, read in blocks. Throws Error(FileNotFound).
std::string sha256OfFile(const std::string& path);

}  // namespace plumb
