#pragma once
// The emulated headset's own TLS certificate, as a HoloLens makes one for its Device Portal:
// self-signed, made at first start, kept afterwards (so that clients can pin it).

#include <filesystem>
#include <string>

namespace plumb::service {

struct DeviceCertificate {
  std::filesystem::path certificatePem;
  std::filesystem::path privateKeyPem;
  std::string sha256Fingerprint;  ///< Of the DER certificate, "AB:CD:..." (as browsers show it).
  bool created = false;           ///< Made by this call (first start).
};

/// Loads the certificate kept in `folder`, or makes a new one (P-256 key, 10 years, named
/// `hostName`, valid for 127.0.0.1 and localhost) and keeps it there (the key readable by the
/// owner only). Throws plumb::Error(WriteFailed / Corrupt) naming the file.
DeviceCertificate loadOrCreateCertificate(const std::filesystem::path& folder,
                                          const std::string& hostName);

}  // namespace plumb::service
