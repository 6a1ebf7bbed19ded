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

QJsonObject editsToJson(const WorkspaceEdits& edits) {
  QJsonArray regroupings;
  for (const WorkspaceRegrouping& step : edits.regroupings) {
    if (step.kind == WorkspaceRegrouping::Kind::Merge)
      regroupings.append(QJsonObject{{"merge", QJsonArray{step.first, step.second}}});
    else
      regroupings.append(QJsonObject{{"split", step.first}});
  }
  QJsonObject names;
  for (const auto& [index, name] : edits.names)
    names.insert(QString::number(index), QString::fromStdString(name));
  QJsonArray excluded;
  for (int index : edits.excluded) excluded.append(index);
  return {{"regroupings", regroupings}, {"names", names}, {"excluded", excluded}};
}

WorkspaceEdits editsFromJson(const QJsonObject& json, const QString& path) {
  const auto bad = [&](const std::string& what) {
    return Error(ErrorCode::InvalidArgument, path.toStdString(), "workspace edits: " + what);
  };
  const auto index = [&](const QJsonValue& v) {
    if (!v.isDouble() || v.toDouble() < 0 || v.toDouble() != double(v.toInt()))
      throw bad("a workspace index is not a whole number >= 0");
    return v.toInt();
  };
  WorkspaceEdits edits;
  for (const QJsonValue v : json.value(QStringLiteral("regroupings")).toArray()) {
    const QJsonObject step = v.toObject();
    if (step.contains(QStringLiteral("merge"))) {
      const QJsonArray pair = step.value(QStringLiteral("merge")).toArray();
      if (pair.size() != 2) throw bad("a merge names two workspaces");
      edits.regroupings.push_back(
          {WorkspaceRegrouping::Kind::Merge, index(pair[0]), index(pair[1])});
    } else if (step.contains(QStringLiteral("split"))) {
      edits.regroupings.push_back(
          {WorkspaceRegrouping::Kind::Split, index(step.value(QStringLiteral("split"))), 0});
    } else {
      throw bad("a regrouping is neither a merge nor a split");
    }
  }
  const QJsonObject names = json.value(QStringLiteral("names")).toObject();
  for (auto it = names.begin(); it != names.end(); ++it) {
    bool ok = false;
    const int at = it.key().toInt(&ok);
    if (!ok || at < 0 || !it.value().isString() || it.value().toString().isEmpty())
      throw bad("a name is not a workspace index with a text");
    edits.names[at] = it.value().toString().toStdString();
  }
  for (const QJsonValue v : json.value(QStringLiteral("excluded")).toArray())
    edits.excluded.insert(index(v));
  return edits;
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
                         {"workspaceEdits", editsToJson(project.edits)},
                         {"devices", array(project.devices)},
                         {"sessions", array(sessions)},
                         {"topics", relativeTo(base, project.topicsPath)}};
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
  project.edits = editsFromJson(root.value(QStringLiteral("workspaceEdits")).toObject(), path);
  for (const QJsonValue v : root.value(QStringLiteral("devices")).toArray())
    project.devices << v.toString();
  for (const QJsonValue v : root.value(QStringLiteral("sessions")).toArray())
    project.sessions << resolved(base, v.toString());
  project.topicsPath = resolved(base, root.value(QStringLiteral("topics")).toString());
  return project;
}

}  // namespace plumb
