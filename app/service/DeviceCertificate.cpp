#include "service/DeviceCertificate.h"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <cstdio>
#include <memory>

#include "headset/common/Error.h"

namespace plumb::service {
namespace {

using X509Ptr = std::unique_ptr<X509, decltype(&X509_free)>;
using KeyPtr = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

std::string fingerprintOf(X509* certificate) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  X509_digest(certificate, EVP_sha256(), digest, &size);
  std::string out;
  char byte[4];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(byte, sizeof byte, i ? ":%02X" : "%02X", digest[i]);
    out += byte;
  }
  return out;
}

X509Ptr readCertificate(const std::filesystem::path& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) return {nullptr, X509_free};
  X509Ptr certificate(PEM_read_X509(file.get(), nullptr, nullptr, nullptr), X509_free);
  if (!certificate) throw Error(ErrorCode::Corrupt, path.string(), "not a PEM certificate");
  return certificate;
}

void addExtension(X509* certificate, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, certificate, certificate, nullptr, nullptr, 0);
  X509_EXTENSION* extension = X509V3_EXT_conf_nid(nullptr, &context, nid, value);
  if (extension) {
    X509_add_ext(certificate, extension, -1);
    X509_EXTENSION_free(extension);
  }
}

// Writes with `write` into a temporary beside `path`, then renames it over `path`.
template <typename Write>
void writePem(const std::filesystem::path& path, mode_t mode, Write write) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    FilePtr file(std::fopen(temporary.c_str(), "wb"));
    if (!file || chmod(temporary.c_str(), mode) != 0 || !write(file.get()))
      throw Error(ErrorCode::WriteFailed, path.string(), "cannot write the certificate files");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw Error(ErrorCode::WriteFailed, path.string(), ec.message());
}

}  // namespace

DeviceCertificate loadOrCreateCertificate(const std::filesystem::path& folder,
                                          const std::string& hostName) {
  DeviceCertificate out;
  out.certificatePem = folder / "device-certificate.pem";
  out.privateKeyPem = folder / "device-key.pem";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(ErrorCode::WriteFailed, folder.string(), ec.message());
  if (std::filesystem::exists(out.privateKeyPem)) {
    if (X509Ptr existing = readCertificate(out.certificatePem)) {
      out.sha256Fingerprint = fingerprintOf(existing.get());
      return out;
    }
  }

  KeyPtr key(EVP_EC_gen("P-256"), EVP_PKEY_free);
  X509Ptr certificate(X509_new(), X509_free);
  if (!key || !certificate)
    throw Error(ErrorCode::WriteFailed, out.privateKeyPem.string(), "cannot make a key");
  X509_set_version(certificate.get(), 2);
  unsigned char serial[16];
  RAND_bytes(serial, sizeof serial);
  serial[0] &= 0x7f;
  BIGNUM* number = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(number, X509_get_serialNumber(certificate.get()));
  BN_free(number);
  X509_gmtime_adj(X509_getm_notBefore(certificate.get()), -24 * 3600);
  X509_gmtime_adj(X509_getm_notAfter(certificate.get()), 10L * 365 * 24 * 3600);
  X509_set_pubkey(certificate.get(), key.get());
  X509_NAME* name = X509_get_subject_name(certificate.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(hostName.c_str()), -1, -1, 0);
  X509_set_issuer_name(certificate.get(), name);
  addExtension(certificate.get(), NID_subject_alt_name, "IP:127.0.0.1,DNS:localhost");
  addExtension(certificate.get(), NID_basic_constraints, "critical,CA:FALSE");
  if (X509_sign(certificate.get(), key.get(), EVP_sha256()) == 0)
    throw Error(ErrorCode::WriteFailed, out.certificatePem.string(), "cannot sign the certificate");

  writePem(out.privateKeyPem, 0600, [&](std::FILE* f) {
    return PEM_write_PrivateKey(f, key.get(), nullptr, nullptr, 0, nullptr, nullptr) == 1;
  });
  writePem(out.certificatePem, 0644,
           [&](std::FILE* f) { return PEM_write_X509(f, certificate.get()) == 1; });
  out.sha256Fingerprint = fingerprintOf(certificate.get());
  out.created = true;
  return out;
}

}  // namespace plumb::service
