#include "device/PortalClient.h"

#include <QBuffer>
#include <QEventLoop>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QNetworkAccessManager>
#include <QNetworkCookie>
#include <QNetworkCookieJar>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QRandomGenerator>
#include <QSslCertificate>
#include <QSslConfiguration>
#include <QTimer>
#include <QUrlQuery>
#include <cstring>
#include <filesystem>

#include "device/DeviceError.h"

namespace plumb::device {
namespace {

using Kind = DeviceError::Kind;

// A multipart/form-data body of one file, read straight from the file: a header, the file's
// bytes, a trailer. Seekable, so that a request can be sent again.
class MultipartSource : public QIODevice {
 public:
  MultipartSource(QByteArray head, QIODevice* content, qint64 contentSize, QByteArray tail)
      : head_(std::move(head)),
        content_(content),
        contentSize_(contentSize),
        tail_(std::move(tail)) {
    open(QIODevice::ReadOnly | QIODevice::Unbuffered);
  }
  bool isSequential() const override { return false; }
  qint64 size() const override { return head_.size() + contentSize_ + tail_.size(); }
  bool atEnd() const override { return pos() >= size(); }

 protected:
  qint64 readData(char* data, qint64 maxSize) override {
    const qint64 at = pos();
    if (at < head_.size()) {
      const qint64 n = std::min<qint64>(maxSize, head_.size() - at);
      std::memcpy(data, head_.constData() + at, size_t(n));
      return n;
    }
    if (at < head_.size() + contentSize_) {
      const qint64 offset = at - head_.size();
      if (!content_->seek(offset)) return -1;
      const qint64 n = content_->read(data, std::min(maxSize, contentSize_ - offset));
      return n <= 0 ? -1 : n;
    }
    const qint64 offset = at - head_.size() - contentSize_;
    if (offset >= tail_.size()) return 0;
    const qint64 n = std::min<qint64>(maxSize, tail_.size() - offset);
    std::memcpy(data, tail_.constData() + offset, size_t(n));
    return n;
  }
  qint64 writeData(const char*, qint64) override { return -1; }

 private:
  QByteArray head_;
  QIODevice* content_;
  qint64 contentSize_;
  QByteArray tail_;
};

QString reasonOf(const QByteArray& body) {
  const QJsonObject o = QJsonDocument::fromJson(body).object();
  const QString reason = o.value(QStringLiteral("Reason")).toString();
  return reason.isEmpty() ? QString::fromUtf8(body.left(200)).trimmed() : reason;
}

}  // namespace

struct PortalClient::Impl {
  DeviceProfile profile;
  QByteArray authorization;
  TrustPrompt trust;
  QNetworkAccessManager manager;
  QString packageFullName;
  int stallMs = 30000;  ///< Without any progress for this long a request counts as cut.

  struct Answer {
    int status = 0;
    QByteArray body;
  };

  bool https() const {
    return profile.url.startsWith(QLatin1String("https:"), Qt::CaseInsensitive);
  }

  QUrl url(const QString& path, const QUrlQuery& query) const {
    QUrl u(profile.url);
    u.setPath(path);
    u.setQuery(query);
    return u;
  }

  QString device() const { return QStringLiteral("%1 (%2)").arg(profile.name, profile.url); }

  QByteArray csrfToken() {
    for (const QNetworkCookie& c : manager.cookieJar()->cookiesForUrl(QUrl(profile.url)))
      if (c.name() == "CSRF-Token") return c.value();
    return {};
  }

  // Fails the certificate check with a reason, or pins a certificate trusted now.
  QString checkCertificate(const QSslCertificate& certificate) {
    const QString fingerprint =
        QString::fromLatin1(certificate.digest(QCryptographicHash::Sha256).toHex(':').toUpper());
    if (profile.fingerprint.isEmpty()) {
      if (trust && trust(profile.name, fingerprint)) {
        profile.fingerprint = fingerprint;
        return {};
      }
      return QStringLiteral(
                 "the certificate of %1 (SHA-256 %2) is not trusted; add the device "
                 "again and trust it")
          .arg(device(), fingerprint);
    }
    if (fingerprint != profile.fingerprint)
      return QStringLiteral(
                 "the certificate of %1 has changed: it was %2 and is now %3. If the "
                 "headset was reset this is expected (remove and add the device "
                 "again); otherwise someone may be intercepting the connection. "
                 "Nothing was sent.")
          .arg(device(), profile.fingerprint, fingerprint);
    return {};
  }

  Answer send(const QByteArray& verb, const QString& path, const QUrlQuery& query,
              QIODevice* body = nullptr, const QByteArray& contentType = {},
              QIODevice* sink = nullptr, const Progress& progress = {}, const QString& what = {}) {
    const bool needsToken = https() && verb != "GET";
    for (int attempt = 0;; ++attempt) {
      if (needsToken && csrfToken().isEmpty()) refreshToken();
      QNetworkRequest request(url(path, query));
      request.setRawHeader("Authorization", authorization);
      if (needsToken) request.setRawHeader("X-CSRF-Token", csrfToken());
      if (!contentType.isEmpty())
        request.setHeader(QNetworkRequest::ContentTypeHeader, contentType);
      if (body) {
        body->seek(0);
        request.setHeader(QNetworkRequest::ContentLengthHeader, body->size());
      } else if (verb != "GET") {
        request.setHeader(QNetworkRequest::ContentLengthHeader, 0);
      }
      request.setTransferTimeout(stallMs);
      request.setAttribute(QNetworkRequest::Http2AllowedAttribute, false);
      if (https()) {
        QSslConfiguration ssl = QSslConfiguration::defaultConfiguration();
        ssl.setPeerVerifyMode(QSslSocket::VerifyNone);  // the pin below is the check
        request.setSslConfiguration(ssl);
      }
      if (sink) sink->seek(0);

      QNetworkReply* reply = manager.sendCustomRequest(request, verb, body);
      QString certificateProblem;
      bool cancelled = false;
      Answer answer;
      QObject::connect(reply, &QNetworkReply::encrypted, reply, [&] {
        certificateProblem = checkCertificate(reply->sslConfiguration().peerCertificate());
        if (!certificateProblem.isEmpty()) reply->abort();
      });
      QObject::connect(reply, &QNetworkReply::readyRead, reply, [&] {
        const int status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
        if (sink && status == 200)
          sink->write(reply->readAll());
        else
          answer.body += reply->readAll();
      });
      auto report = [&](qint64 done, qint64 total) {
        if (progress.cancelled()) {
          cancelled = true;
          reply->abort();
        } else if (progress.report && total > 0) {
          progress.report(what.toStdString(), double(done) / double(total));
        }
      };
      QObject::connect(reply, &QNetworkReply::uploadProgress, reply, report);
      QObject::connect(reply, &QNetworkReply::downloadProgress, reply, report);
      QTimer cancelPoll;
      QObject::connect(&cancelPoll, &QTimer::timeout, reply, [&] {
        if (progress.cancelled()) {
          cancelled = true;
          reply->abort();
        }
      });
      cancelPoll.start(100);
      QEventLoop loop;
      QObject::connect(reply, &QNetworkReply::finished, &loop, &QEventLoop::quit);
      if (!reply->isFinished()) loop.exec();
      cancelPoll.stop();
      answer.status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
      const QNetworkReply::NetworkError error = reply->error();
      const QString errorText = reply->errorString();
      const qint64 declared = reply->header(QNetworkRequest::ContentLengthHeader).toLongLong();
      reply->deleteLater();

      if (cancelled)
        throw DeviceError(
            Kind::Cancelled,
            QStringLiteral("%1 cancelled by the user").arg(what.isEmpty() ? path : what));
      if (!certificateProblem.isEmpty())
        throw DeviceError(
            profile.fingerprint.isEmpty() ? Kind::UntrustedCertificate : Kind::CertificateChanged,
            certificateProblem);
      if (answer.status == 0 || (error != QNetworkReply::NoError && answer.status == 200))
        throw DeviceError(
            Kind::Unreachable,
            QStringLiteral("the connection to %1 failed: %2").arg(device(), errorText));
      if (answer.status == 401)
        throw DeviceError(
            Kind::Unauthorized,
            QStringLiteral("%1 refused the user '%2' or the password").arg(device(), profile.user),
            401);
      if (answer.status == 403 && needsToken && attempt == 0 && answer.body.contains("CSRF")) {
        manager.setCookieJar(new QNetworkCookieJar);  // a stale token: fetch a fresh one
        continue;
      }
      if (answer.status == 404)
        throw DeviceError(Kind::NotFound,
                          QStringLiteral("%1 has no %2: %3")
                              .arg(device(), what.isEmpty() ? path : what, reasonOf(answer.body)),
                          404);
      if (answer.status >= 400)
        throw DeviceError(Kind::Refused,
                          QStringLiteral("%1 refused %2 (HTTP %3): %4")
                              .arg(device(), what.isEmpty() ? path : what)
                              .arg(answer.status)
                              .arg(reasonOf(answer.body)),
                          answer.status);
      if (sink && declared > 0 && sink->pos() != declared)
        throw DeviceError(Kind::Unreachable,
                          QStringLiteral("the download of %1 from %2 stopped after %3 of %4 bytes")
                              .arg(what, device())
                              .arg(sink->pos())
                              .arg(declared));
      return answer;
    }
  }

  void refreshToken() {
    send("GET", QStringLiteral("/api/filesystem/apps/knownfolders"), {});
    if (csrfToken().isEmpty())
      throw DeviceError(
          Kind::Refused,
          QStringLiteral("%1 set no CSRF-Token cookie; is it a Device Portal?").arg(device()));
  }

  QUrlQuery fileQuery(const QString& folder, const QString& name = {}) {
    // Every value percent-encoded here: QUrlQuery would leave '+' (read as a space) and '&'
    // in a name as they are.
    auto item = [](const char* key, const QString& value) {
      return QByteArray(key) + '=' + QUrl::toPercentEncoding(value);
    };
    QByteArray text = item("knownfolderid", QStringLiteral("LocalAppData")) + '&' +
                      item("packagefullname", packageName()) + '&' + item("path", folder);
    if (!name.isEmpty()) text += '&' + item("filename", name);
    return QUrlQuery(QString::fromLatin1(text));
  }

  QString packageName() {
    if (!packageFullName.isEmpty()) return packageFullName;
    const QByteArray body =
        send("GET", QStringLiteral("/api/app/packagemanager/packages"), {}).body;
    for (const QJsonValue& v : QJsonDocument::fromJson(body)
                                   .object()
                                   .value(QStringLiteral("InstalledPackages"))
                                   .toArray()) {
      const QJsonObject p = v.toObject();
      if (p.value(QStringLiteral("Name")).toString() == QLatin1String("Plumb") ||
          p.value(QStringLiteral("PackageFullName")).toString().startsWith(QLatin1String("Plumb.")))
        return packageFullName = p.value(QStringLiteral("PackageFullName")).toString();
    }
    throw DeviceError(Kind::NotFound,
                      QStringLiteral("the Plumb app is not installed on %1").arg(device()));
  }

  void upload(const QString& folder, const QString& remoteName, QIODevice& content, qint64 size,
              const Progress& progress) {
    const QByteArray boundary =
        "plumb" + QByteArray::number(QRandomGenerator::global()->generate64(), 16);
    QByteArray head = "--" + boundary +
                      "\r\nContent-Disposition: form-data; name=\"file\"; filename=\"" +
                      remoteName.toUtf8() + "\"\r\nContent-Type: application/octet-stream\r\n\r\n";
    MultipartSource source(head, &content, size, "\r\n--" + boundary + "--\r\n");
    QUrlQuery query = fileQuery(folder);
    query.addQueryItem(QStringLiteral("extract"), QStringLiteral("false"));
    // The boundary unquoted: the device portal mishandles a quoted one.
    send("POST", QStringLiteral("/api/filesystem/apps/file"), query, &source,
         "multipart/form-data; boundary=" + boundary, nullptr, progress,
         QStringLiteral("uploading %1").arg(remoteName));
  }
};

PortalClient::PortalClient(DeviceProfile profile, QString password, TrustPrompt trust)
    : impl_(std::make_unique<Impl>()) {
  impl_->profile = std::move(profile);
  impl_->trust = std::move(trust);
  impl_->authorization =
      "Basic " + (impl_->profile.user + QLatin1Char(':') + password).toUtf8().toBase64();
  impl_->manager.setRedirectPolicy(QNetworkRequest::ManualRedirectPolicy);
}

PortalClient::~PortalClient() = default;

const DeviceProfile& PortalClient::profile() const {
  return impl_->profile;
}

QString PortalClient::packageFullName() {
  return impl_->packageName();
}

QVector<PortalItem> PortalClient::list(const QString& folder) {
  const QByteArray body = impl_
                              ->send("GET", QStringLiteral("/api/filesystem/apps/files"),
                                     impl_->fileQuery(folder), nullptr, {}, nullptr, {}, folder)
                              .body;
  QVector<PortalItem> out;
  for (const QJsonValue& v :
       QJsonDocument::fromJson(body).object().value(QStringLiteral("Items")).toArray()) {
    const QJsonObject o = v.toObject();
    out.push_back({o.value(QStringLiteral("Name")).toString(),
                   qint64(o.value(QStringLiteral("FileSize")).toDouble()),
                   (o.value(QStringLiteral("Type")).toInt() & 0x10) != 0});
  }
  return out;
}

QByteArray PortalClient::downloadBytes(const QString& folder, const QString& name) {
  QBuffer buffer;
  buffer.open(QIODevice::ReadWrite);
  impl_->send("GET", QStringLiteral("/api/filesystem/apps/file"), impl_->fileQuery(folder, name),
              nullptr, {}, &buffer, {}, folder + QLatin1Char('\\') + name);
  return buffer.data();
}

qint64 PortalClient::download(const QString& folder, const QString& name, const QString& localPath,
                              const Progress& progress) {
  const QString partial = localPath + QStringLiteral(".part");
  QFile file(partial);
  if (!file.open(QIODevice::ReadWrite | QIODevice::Truncate))
    throw DeviceError(Kind::Refused, QStringLiteral("cannot write %1").arg(partial));
  try {
    impl_->send("GET", QStringLiteral("/api/filesystem/apps/file"), impl_->fileQuery(folder, name),
                nullptr, {}, &file, progress, QStringLiteral("downloading %1").arg(name));
  } catch (...) {
    file.remove();
    throw;
  }
  const qint64 size = file.pos();
  file.resize(size);
  file.close();
  std::error_code ec;
  std::filesystem::rename(partial.toStdString(), localPath.toStdString(), ec);
  if (ec)
    throw DeviceError(
        Kind::Refused,
        QStringLiteral("cannot write %1: %2").arg(localPath, QString::fromStdString(ec.message())));
  return size;
}

void PortalClient::upload(const QString& folder, const QString& remoteName,
                          const QString& localPath, const Progress& progress) {
  QFile file(localPath);
  if (!file.open(QIODevice::ReadOnly))
    throw DeviceError(Kind::Refused, QStringLiteral("cannot read %1").arg(localPath));
  impl_->upload(folder, remoteName, file, file.size(), progress);
}

void PortalClient::uploadBytes(const QString& folder, const QString& remoteName,
                               const QByteArray& bytes) {
  QBuffer buffer;
  buffer.setData(bytes);
  buffer.open(QIODevice::ReadOnly);
  impl_->upload(folder, remoteName, buffer, bytes.size(), {});
}

void PortalClient::remove(const QString& folder, const QString& name) {
  impl_->send("DELETE", QStringLiteral("/api/filesystem/apps/file"), impl_->fileQuery(folder, name),
              nullptr, {}, nullptr, {}, folder + QLatin1Char('\\') + name);
}

void PortalClient::rename(const QString& folder, const QString& name, const QString& newName) {
  QUrlQuery query = impl_->fileQuery(folder, name);
  query.addQueryItem(QStringLiteral("newfilename"),
                     QString::fromLatin1(QUrl::toPercentEncoding(newName)));
  impl_->send("POST", QStringLiteral("/api/filesystem/apps/rename"), query, nullptr, {}, nullptr,
              {}, folder + QLatin1Char('\\') + name);
}

}  // namespace plumb::device
