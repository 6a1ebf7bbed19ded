#include "core/SiteProject.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "core/ParameterCatalog.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

constexpr int kProjectVersion = 1;

QString relativeTo(const QDir& base, const QString& path) {
  if (path.isEmpty()) return path;
  const QString relative = base.relativeFilePath(path);
  return relative.startsWith(QLatin1String("..")) ? QFileInfo(path).absoluteFilePath() : relative;
}

QString resolved(const QDir& base, const QString& path) {
  return path.isEmpty() ? path : QDir::cleanPath(base.absoluteFilePath(path));
}

QJsonArray array(const QStringList& list) {
  QJsonArray out;
  for (const QString& s : list) out.append(s);
  return out;
}

}  // namespace

void saveSiteProject(const SiteProject& project, const QString& path) {
  const QDir base = QFileInfo(path).absoluteDir();
  QJsonObject parameters;
  for (const ParameterSpec& spec : packParameterSpecs())
    parameters.insert(QString::fromLatin1(spec.option), parameterValue(project.parameters, spec));
  QStringList sessions;
  for (const QString& s : project.sessions) sessions << relativeTo(base, s);
  const QJsonObject root{{"plumbSite", kProjectVersion},
                         {"model", QJsonObject{{"path", relativeTo(base, project.modelPath)},
                                               {"sha256", project.modelSha256}}},
                         {"pack", relativeTo(base, project.packPath)},
                         {"parameters", parameters},
                         {"devices", array(project.devices)},
                         {"sessions", array(sessions)}};
  writeFileAtomically(path.toStdString(), QJsonDocument(root).toJson().toStdString());
}

SiteProject loadSiteProject(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw Error(ErrorCode::FileNotFound, path.toStdString(), "cannot open the project");
  QJsonParseError parseError{};
  const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (!document.isObject())
    throw Error(ErrorCode::FileUnreadable, path.toStdString(),
                "not a Plumb project (" + parseError.errorString().toStdString() + ")");
  const QJsonObject root = document.object();
  const int version = root.value(QStringLiteral("plumbSite")).toInt(0);
  if (version == 0)
    throw Error(ErrorCode::FileUnreadable, path.toStdString(), "not a Plumb project");
  if (version > kProjectVersion)
    throw Error(ErrorCode::UnsupportedVersion, path.toStdString(),
                "written by a newer Plumb (project version " + std::to_string(version) + ")");
  const QDir base = QFileInfo(path).absoluteDir();
  SiteProject project;
  const QJsonObject model = root.value(QStringLiteral("model")).toObject();
  project.modelPath = resolved(base, model.value(QStringLiteral("path")).toString());
  project.modelSha256 = model.value(QStringLiteral("sha256")).toString();
  project.packPath = resolved(base, root.value(QStringLiteral("pack")).toString());
  const QJsonObject parameters = root.value(QStringLiteral("parameters")).toObject();
  for (const ParameterSpec& spec : packParameterSpecs()) {
    const QJsonValue v = parameters.value(QString::fromLatin1(spec.option));
    if (!v.isDouble()) continue;  // absent: the default
    try {
      setParameterValue(project.parameters, spec, v.toDouble());  // range-checked
    } catch (const Error& e) {
      throw Error(ErrorCode::InvalidArgument, path.toStdString(), e.detail());
    }
  }
  for (const QJsonValue& v : root.value(QStringLiteral("devices")).toArray())
    project.devices << v.toString();
  for (const QJsonValue& v : root.value(QStringLiteral("sessions")).toArray())
    project.sessions << resolved(base, v.toString());
  return project;
}

}  // namespace plumb
