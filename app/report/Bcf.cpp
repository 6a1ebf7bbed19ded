#include "report/Bcf.h"

#include <QDateTime>
#include <QRegularExpression>
#include <QUuid>
#include <algorithm>

#include "headset/common/Error.h"
#include "report/Zip.h"

namespace plumb {
namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}
std::string s(const QString& text) {
  return text.toStdString();
}
QString num(double v) {
  return QString::number(v, 'g', 12);
}

void addVector(XmlNode& parent, const QString& name, const Vec3d& v) {
  XmlNode& n = parent.add(name);
  n.add(QStringLiteral("X"), num(v.x()));
  n.add(QStringLiteral("Y"), num(v.y()));
  n.add(QStringLiteral("Z"), num(v.z()));
}

Vec3d readVector(const XmlNode* n) {
  if (n == nullptr) return Vec3d::Zero();
  return {n->childText(QStringLiteral("X")).toDouble(),
          n->childText(QStringLiteral("Y")).toDouble(),
          n->childText(QStringLiteral("Z")).toDouble()};
}

XmlNode markup(const BcfProject& project, const BcfTopic& t, BcfVersion version) {
  const bool v3 = version == BcfVersion::V3_0;
  XmlNode root(QStringLiteral("Markup"));
  if (!project.modelFilename.empty()) {
    XmlNode& header = root.add(QStringLiteral("Header"));
    XmlNode& file = (v3 ? header.add(QStringLiteral("Files")) : header).add(QStringLiteral("File"));
    file.setAttribute(v3 ? QStringLiteral("IsExternal") : QStringLiteral("isExternal"),
                      QStringLiteral("true"));
    file.add(QStringLiteral("Filename"), q(project.modelFilename));
  }
  XmlNode& topic = root.add(QStringLiteral("Topic"));
  topic.setAttribute(QStringLiteral("Guid"), q(t.guid));
  if (v3 || !t.topicType.empty()) topic.setAttribute(QStringLiteral("TopicType"), q(t.topicType));
  if (v3 || !t.topicStatus.empty())
    topic.setAttribute(QStringLiteral("TopicStatus"), q(t.topicStatus));
  topic.add(QStringLiteral("Title"), q(t.title));
  if (v3 && !t.labels.empty()) {
    XmlNode& labels = topic.add(QStringLiteral("Labels"));
    for (const std::string& l : t.labels) labels.add(QStringLiteral("Label"), q(l));
  } else {
    for (const std::string& l : t.labels) topic.add(QStringLiteral("Labels"), q(l));
  }
  topic.add(QStringLiteral("CreationDate"), q(t.creationDate));
  topic.add(QStringLiteral("CreationAuthor"), q(t.author));
  if (!t.description.empty()) topic.add(QStringLiteral("Description"), q(t.description));
  if (!t.camera && t.snapshotPng.empty()) return root;
  XmlNode& viewpoints =
      v3 ? topic.add(QStringLiteral("Viewpoints")).add(QStringLiteral("ViewPoint"))
         : root.add(QStringLiteral("Viewpoints"));
  viewpoints.setAttribute(QStringLiteral("Guid"), q(t.viewpointGuid));
  if (t.camera) viewpoints.add(QStringLiteral("Viewpoint"), QStringLiteral("viewpoint.bcfv"));
  if (!t.snapshotPng.empty())
    viewpoints.add(QStringLiteral("Snapshot"), QStringLiteral("snapshot.png"));
  return root;
}

XmlNode visualization(const BcfTopic& t, BcfVersion version, Bcf3Colouring colouring) {
  const bool v3 = version == BcfVersion::V3_0;
  XmlNode root(QStringLiteral("VisualizationInfo"));
  root.setAttribute(QStringLiteral("Guid"), q(t.viewpointGuid));
  XmlNode& components = root.add(QStringLiteral("Components"));
  if (!t.ifcGuids.empty()) {
    XmlNode& selection = components.add(QStringLiteral("Selection"));
    for (const std::string& g : t.ifcGuids)
      selection.add(QStringLiteral("Component")).setAttribute(QStringLiteral("IfcGuid"), q(g));
  }
  components.add(QStringLiteral("Visibility"))
      .setAttribute(QStringLiteral("DefaultVisibility"), QStringLiteral("true"));
  if (!t.ifcGuids.empty() && (!v3 || colouring == Bcf3Colouring::SchemaColour)) {
    XmlNode& colour = components.add(QStringLiteral("Coloring")).add(QStringLiteral("Color"));
    colour.setAttribute(QStringLiteral("Color"), QStringLiteral("E8412C"));
    XmlNode& coloured = v3 ? colour.add(QStringLiteral("Components")) : colour;  // 3.0 wraps them
    for (const std::string& g : t.ifcGuids)
      coloured.add(QStringLiteral("Component")).setAttribute(QStringLiteral("IfcGuid"), q(g));
  }
  const BcfCamera& c = *t.camera;
  XmlNode& camera = root.add(QStringLiteral("PerspectiveCamera"));
  addVector(camera, QStringLiteral("CameraViewPoint"), c.viewPoint);
  addVector(camera, QStringLiteral("CameraDirection"), c.direction.normalized());
  addVector(camera, QStringLiteral("CameraUpVector"), c.up.normalized());
  camera.add(QStringLiteral("FieldOfView"), num(c.fieldOfViewDeg));
  if (v3) camera.add(QStringLiteral("AspectRatio"), num(c.aspectRatio));
  return root;
}

bool isXmlDocument(const std::string& name) {
  for (const char* ext : {".bcf", ".bcfv", ".bcfp", ".version", ".xml"}) {
    const std::string e(ext);
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

BcfTopic readTopic(const BcfArchive& archive, const std::string& folder, const XmlNode& root) {
  BcfTopic t;
  const XmlNode* topic = root.child(QStringLiteral("Topic"));
  if (topic == nullptr) return t;
  t.guid = s(topic->attribute(QStringLiteral("Guid")));
  t.topicType = s(topic->attribute(QStringLiteral("TopicType")));
  t.topicStatus = s(topic->attribute(QStringLiteral("TopicStatus")));
  t.title = s(topic->childText(QStringLiteral("Title")));
  t.description = s(topic->childText(QStringLiteral("Description")));
  t.creationDate = s(topic->childText(QStringLiteral("CreationDate")));
  t.author = s(topic->childText(QStringLiteral("CreationAuthor")));
  for (const XmlNode* l : topic->childrenNamed(QStringLiteral("Labels"))) {
    if (l->children.empty() && !l->text.isEmpty()) t.labels.push_back(s(l->text));  // 2.1
    for (const XmlNode* label : l->childrenNamed(QStringLiteral("Label")))
      t.labels.push_back(s(label->text));
  }
  if (std::find(t.labels.begin(), t.labels.end(), "Plumb") != t.labels.end()) {
    static const QRegularExpression centred(
        QStringLiteral("centred at \\(([-+0-9.eE]+), ([-+0-9.eE]+), ([-+0-9.eE]+)\\)"));
    if (const QRegularExpressionMatch m = centred.match(q(t.description)); m.hasMatch())
      t.place = Vec3d(m.captured(1).toDouble(), m.captured(2).toDouble(), m.captured(3).toDouble());
  }
  t.modifiedDate = s(topic->childText(QStringLiteral("ModifiedDate")));
  t.assignedTo = s(topic->childText(QStringLiteral("AssignedTo")));
  for (const XmlNode* c : bcfMarkupComments(root))
    t.comments.push_back({s(c->childText(QStringLiteral("Date"))),
                          s(c->childText(QStringLiteral("Author"))),
                          s(c->childText(QStringLiteral("Comment")))});
  // 2.1 lists viewpoints in Markup, 3.0 inside Topic.
  const XmlNode* viewpoint = root.child(QStringLiteral("Viewpoints"));
  if (const XmlNode* inTopic = topic->child(QStringLiteral("Viewpoints")))
    viewpoint = inTopic->child(QStringLiteral("ViewPoint"));
  if (viewpoint == nullptr) return t;
  t.viewpointGuid = s(viewpoint->attribute(QStringLiteral("Guid")));
  const std::string snapshot = s(viewpoint->childText(QStringLiteral("Snapshot")));
  if (const auto it = archive.files.find(folder + snapshot);
      !snapshot.empty() && it != archive.files.end())
    t.snapshotPng = it->second;
  const std::string file = s(viewpoint->childText(QStringLiteral("Viewpoint")));
  const auto doc = archive.documents.find(folder + file);
  if (file.empty() || doc == archive.documents.end()) return t;
  if (const XmlNode* components = doc->second.child(QStringLiteral("Components")))
    if (const XmlNode* selection = components->child(QStringLiteral("Selection")))
      for (const XmlNode* c : selection->childrenNamed(QStringLiteral("Component")))
        t.ifcGuids.push_back(s(c->attribute(QStringLiteral("IfcGuid"))));
  if (const XmlNode* camera = doc->second.child(QStringLiteral("PerspectiveCamera"))) {
    BcfCamera c;
    c.viewPoint = readVector(camera->child(QStringLiteral("CameraViewPoint")));
    c.direction = readVector(camera->child(QStringLiteral("CameraDirection")));
    c.up = readVector(camera->child(QStringLiteral("CameraUpVector")));
    c.fieldOfViewDeg = camera->childText(QStringLiteral("FieldOfView")).toDouble();
    if (const XmlNode* aspect = camera->child(QStringLiteral("AspectRatio")))
      c.aspectRatio = aspect->text.toDouble();
    t.camera = c;
  }
  return t;
}

}  // namespace

std::string stableUuid(const std::string& name) {
  static const QUuid plumbNamespace(QStringLiteral("6f1d3c2a-5b8e-4e0f-9a71-2c4d8b3e9f10"));
  return s(QUuid::createUuidV5(plumbNamespace, q(name)).toString(QUuid::WithoutBraces));
}

std::string isoUtcNow() {
  return s(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
}

void writeBcf(const std::string& path, const BcfProject& project,
              const std::vector<BcfTopic>& topics, BcfVersion version, Bcf3Colouring colouring) {
  const bool v3 = version == BcfVersion::V3_0;
  std::vector<ZipEntry> entries;
  XmlNode versionDoc(QStringLiteral("Version"));
  versionDoc.setAttribute(QStringLiteral("VersionId"),
                          v3 ? QStringLiteral("3.0") : QStringLiteral("2.1"));
  if (!v3) versionDoc.add(QStringLiteral("DetailedVersion"), QStringLiteral("2.1"));
  entries.push_back({"bcf.version", writeXml(versionDoc)});
  XmlNode projectDoc(v3 ? QStringLiteral("ProjectInfo") : QStringLiteral("ProjectExtension"));
  XmlNode& p = projectDoc.add(QStringLiteral("Project"));
  p.setAttribute(QStringLiteral("ProjectId"), q(project.projectId));
  if (!project.name.empty()) p.add(QStringLiteral("Name"), q(project.name));
  if (!v3) projectDoc.add(QStringLiteral("ExtensionSchema"));
  entries.push_back({"project.bcfp", writeXml(projectDoc)});
  if (v3) {
    // The topic types and statuses the archive uses, as 3.0 asks.
    XmlNode extensions(QStringLiteral("Extensions"));
    XmlNode& types = extensions.add(QStringLiteral("TopicTypes"));
    XmlNode& statuses = extensions.add(QStringLiteral("TopicStatuses"));
    std::vector<std::string> seenTypes, seenStatuses;
    for (const BcfTopic& t : topics) {
      if (std::find(seenTypes.begin(), seenTypes.end(), t.topicType) == seenTypes.end()) {
        seenTypes.push_back(t.topicType);
        types.add(QStringLiteral("TopicType"), q(t.topicType));
      }
      if (std::find(seenStatuses.begin(), seenStatuses.end(), t.topicStatus) ==
          seenStatuses.end()) {
        seenStatuses.push_back(t.topicStatus);
        statuses.add(QStringLiteral("TopicStatus"), q(t.topicStatus));
      }
    }
    // A status to close topics with, for the tracker and for a later review (BcfUpdate).
    if (std::find(seenStatuses.begin(), seenStatuses.end(), "Closed") == seenStatuses.end())
      statuses.add(QStringLiteral("TopicStatus"), QStringLiteral("Closed"));
    entries.push_back({"extensions.xml", writeXml(extensions)});
  }
  for (const BcfTopic& t : topics) {
    const std::string folder = t.guid + "/";
    entries.push_back({folder, {}});
    entries.push_back({folder + "markup.bcf", writeXml(markup(project, t, version))});
    if (t.camera)
      entries.push_back(
          {folder + "viewpoint.bcfv", writeXml(visualization(t, version, colouring))});
    if (!t.snapshotPng.empty()) entries.push_back({folder + "snapshot.png", t.snapshotPng});
  }
  writeZipAtomically(path, entries);
}

BcfArchive readBcf(const std::string& path) {
  BcfArchive archive;
  for (ZipEntry& e : readZip(path)) {
    if (e.isFolder()) {
      archive.folders.push_back(e.name);
    } else if (isXmlDocument(e.name)) {
      archive.documents.emplace(e.name, parseXml(e.bytes, path + "!" + e.name));
    } else {
      archive.files.emplace(e.name, std::move(e.bytes));
    }
  }
  const auto version = archive.documents.find("bcf.version");
  if (version == archive.documents.end())
    throw Error(ErrorCode::UnsupportedFormat, path, "not a BCF archive (no bcf.version)");
  archive.versionId = s(version->second.attribute(QStringLiteral("VersionId")));
  archive.topics = bcfTopicsOf(archive);
  return archive;
}

std::vector<const XmlNode*> bcfMarkupComments(const XmlNode& markup) {
  // 2.1 lists comments in Markup, 3.0 inside Topic > Comments.
  if (const XmlNode* topic = markup.child(QStringLiteral("Topic")))
    if (const XmlNode* list = topic->child(QStringLiteral("Comments")))
      return list->childrenNamed(QStringLiteral("Comment"));
  return markup.childrenNamed(QStringLiteral("Comment"));
}

std::string bcfFolderOf(const std::string& entry) {
  const auto slash = entry.rfind('/');
  return slash == std::string::npos ? std::string() : entry.substr(0, slash + 1);
}

std::vector<BcfTopic> bcfTopicsOf(const BcfArchive& archive) {
  std::vector<BcfTopic> topics;
  for (const auto& [name, doc] : archive.documents) {
    const std::string folder = bcfFolderOf(name);
    if (name == folder + "markup.bcf" && !folder.empty())
      topics.push_back(readTopic(archive, folder, doc));
  }
  return topics;
}

void addBcfTopic(BcfArchive& archive, const BcfProject& project, const BcfTopic& topic,
                 BcfVersion version, Bcf3Colouring colouring) {
  const std::string folder = topic.guid + "/";
  archive.folders.push_back(folder);
  archive.documents[folder + "markup.bcf"] = markup(project, topic, version);
  if (topic.camera)
    archive.documents[folder + "viewpoint.bcfv"] = visualization(topic, version, colouring);
  if (!topic.snapshotPng.empty()) archive.files[folder + "snapshot.png"] = topic.snapshotPng;
  archive.topics.push_back(topic);
}

void writeBcfArchive(const std::string& path, const BcfArchive& archive) {
  std::vector<ZipEntry> entries;
  for (const std::string& f : archive.folders) entries.push_back({f, {}});
  for (const auto& [name, doc] : archive.documents) entries.push_back({name, writeXml(doc)});
  for (const auto& [name, bytes] : archive.files) entries.push_back({name, bytes});
  writeZipAtomically(path, entries);
}

std::vector<std::string> procoreProblems(const BcfArchive& archive) {
  std::vector<std::string> problems;
  if (archive.versionId != "2.1")
    problems.push_back("version " + archive.versionId + " (Procore reads BCF 2.1 only)");
  static const QRegularExpression email(QStringLiteral("^[^@\\s]+@[^@\\s]+\\.[^@\\s]+$"));
  for (const BcfTopic& t : archive.topics) {
    const std::string who = "topic " + (t.guid.empty() ? std::string("(no Guid)") : t.guid);
    if (t.guid.empty()) problems.push_back(who + ": no Guid");
    if (t.title.empty()) problems.push_back(who + ": no Title");
    if (t.creationDate.empty()) problems.push_back(who + ": no CreationDate");
    if (!email.match(q(t.author)).hasMatch())
      problems.push_back(who + ": CreationAuthor '" + t.author + "' is not an e-mail address");
    if (!t.camera && t.snapshotPng.empty()) problems.push_back(who + ": no snapshot or viewpoint");
    if (t.ifcGuids.empty()) problems.push_back(who + ": no linked element");
  }
  return problems;
}

}  // namespace plumb
