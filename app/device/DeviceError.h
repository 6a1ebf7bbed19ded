#pragma once
// What can go wrong between the desktop and a headset, as a sentence the user can act on.

#include <QString>
#include <stdexcept>

namespace plumb::device {

class DeviceError : public std::runtime_error {
 public:
  enum class Kind {
    Unreachable,           ///< No connection, or it was cut (a retry may help).
    Unauthorized,          ///< 401: wrong user or password.
    UntrustedCertificate,  ///< Not pinned yet, and the user did not trust it.
    CertificateChanged,    ///< Differs from the pinned one.
    Refused,               ///< Any other HTTP error answer.
    NotFound,              ///< 404.
    Verification,          ///< The data arrived but does not check out.
    Cancelled,
  };
  DeviceError(Kind kind, const QString& message, int httpStatus = 0)
      : std::runtime_error(message.toStdString()), kind_(kind), httpStatus_(httpStatus) {}
  Kind kind() const { return kind_; }
  int httpStatus() const { return httpStatus_; }
  QString message() const { return QString::fromStdString(what()); }
  /// A cut connection or a damaged transfer: trying again may succeed.
  bool retryable() const { return kind_ == Kind::Unreachable || kind_ == Kind::Verification; }

 private:
  Kind kind_;
  int httpStatus_;
};

}  // namespace plumb::device
