// plumb-headset: the Plumb app's engine hosted as the headset hosts it, behind the HoloLens's
// Windows Device Portal. Here it runs as an emulator on loopback, with the sensor simulator
// standing in for the depth camera.

#include <pthread.h>

#include <csignal>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <cstdio>
#include <filesystem>

#include "core/ErrorText.h"
#include "headset/common/Error.h"
#include "service/DeviceCertificate.h"
#include "service/HeadsetApp.h"
#include "service/PortalServer.h"

namespace {

constexpr const char* kPackageFullName =
    "Plumb.Headset_" PLUMB_VERSION_STRING ".0_arm64__p1umbh0l0s2e7";

/// SIGINT and SIGTERM, which only the main thread takes (sigwait): blocked before any thread
/// starts, so that every thread inherits the block and none of the server's threads swallows
/// the signal that should stop the service.
sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

int fail(const QString& text) {
  std::fprintf(stderr, "plumb-headset: %s\n", qPrintable(text));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const sigset_t stop = stopSignals();
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("plumb-headset"));
  QCoreApplication::setApplicationVersion(QStringLiteral(PLUMB_VERSION_STRING));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "The Plumb headset service: the engine behind the HoloLens Device Portal, emulated."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption root(QStringLiteral("root"),
                                QStringLiteral("The device's storage: the app's LocalAppData "
                                               "folder (LocalState) and the service's own files."),
                                QStringLiteral("DIR"));
  const QCommandLineOption listen(QStringLiteral("listen"),
                                  QStringLiteral("HTTPS address (port 0: any free port)."),
                                  QStringLiteral("HOST:PORT"), QStringLiteral("127.0.0.1:0"));
  const QCommandLineOption user(QStringLiteral("user"), QStringLiteral("Device Portal user."),
                                QStringLiteral("U"));
  const QCommandLineOption passwordFile(QStringLiteral("password-file"),
                                        QStringLiteral("File holding the password."),
                                        QStringLiteral("F"));
  const QCommandLineOption httpPort(QStringLiteral("http-port"),
                                    QStringLiteral("Also serve plain HTTP on 127.0.0.1:P (as the "
                                                   "USB link does)."),
                                    QStringLiteral("P"));
  const QCommandLineOption scene(QStringLiteral("scene"),
                                 QStringLiteral("As-built model for scripted sessions."),
                                 QStringLiteral("MODEL"));
  const QCommandLineOption deviations(QStringLiteral("deviations"),
                                      QStringLiteral("Deviation spec applied to the scene."),
                                      QStringLiteral("SPEC"));
  const QCommandLineOption quota(QStringLiteral("quota-mb"),
                                 QStringLiteral("Most that LocalState may hold (MB)."),
                                 QStringLiteral("MB"), QStringLiteral("8192"));
  parser.addOptions({root, listen, user, passwordFile, httpPort, scene, deviations, quota});
  parser.process(app);
  if (!parser.isSet(root) || !parser.isSet(user) || !parser.isSet(passwordFile))
    return fail(QStringLiteral("--root, --user and --password-file are required"));

  QFile secret(parser.value(passwordFile));
  if (!secret.open(QIODevice::ReadOnly))
    return fail(QStringLiteral("cannot read the password file %1").arg(secret.fileName()));
  const QByteArray password = secret.readAll().trimmed();
  if (password.isEmpty())
    return fail(QStringLiteral("the password file %1 is empty").arg(secret.fileName()));

  const QString address = parser.value(listen);
  const int colon = address.lastIndexOf(QLatin1Char(':'));
  bool portOk = false;
  const int port = address.mid(colon + 1).toInt(&portOk);
  if (colon <= 0 || !portOk || port < 0 || port > 65535)
    return fail(QStringLiteral("--listen wants HOST:PORT, not '%1'").arg(address));
  const std::string host = address.left(colon).toStdString();
  bool quotaOk = false;
  const double quotaMb = parser.value(quota).toDouble(&quotaOk);
  if (!quotaOk || quotaMb <= 0) return fail(QStringLiteral("--quota-mb wants a positive number"));

  try {
    const std::filesystem::path base = parser.value(root).toStdString();
    const std::filesystem::path packageFolder = base / "LocalAppData" / kPackageFullName;
    const std::filesystem::path serviceFolder = base / "DevicePortal";
    const plumb::service::DeviceCertificate certificate =
        plumb::service::loadOrCreateCertificate(serviceFolder, "HOLOLENS-EMULATOR");

    plumb::service::HeadsetApp headset({packageFolder / "LocalState", serviceFolder / "recording",
                                        parser.value(scene), parser.value(deviations)});
    plumb::service::PortalConfig config;
    config.root = packageFolder;
    config.uploadFolder = serviceFolder / "uploads";
    config.packageFullName = kPackageFullName;
    config.user = parser.value(user).toStdString();
    config.password = password.toStdString();
    config.quotaBytes = std::uint64_t(quotaMb * 1024 * 1024);
    config.onFilesChanged = [&headset](const std::filesystem::path& folder) {
      headset.filesChanged(folder);
    };
    plumb::service::PortalServer server(config);
    const int httpsPort = server.startHttps(host, port, certificate);
    std::printf("plumb-headset %s: %s certificate SHA-256 %s\n", PLUMB_VERSION_STRING,
                certificate.created ? "made a new" : "kept its",
                certificate.sha256Fingerprint.c_str());
    std::printf("package %s, LocalState %s\n", kPackageFullName,
                (packageFolder / "LocalState").c_str());
    std::printf("listening on https://%s:%d\n", host.c_str(), httpsPort);
    if (parser.isSet(httpPort)) {
      const int plain = server.startHttp(parser.value(httpPort).toInt());
      std::printf("listening on http://127.0.0.1:%d\n", plain);
    }
    std::fflush(stdout);

    int signal = 0;
    sigwait(&stop, &signal);
    server.stop();
    headset.waitUntilIdle();
    return 0;
  } catch (const plumb::Error& e) {
    return fail(plumb::userMessage(e));
  } catch (const std::exception& e) {
    return fail(QString::fromLocal8Bit(e.what()));
  }
}
