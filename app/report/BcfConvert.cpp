#include "report/BcfConvert.h"

#include <algorithm>

#include "report/BcfConvertParts.h"
#include "report/BcfExtensions.h"

namespace plumb {
namespace {

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

/// Width over height of a PNG, from its header; none when `png` is not one.
std::optional<double> pngAspect(const std::string& png) {
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return std::nullopt;
  const auto word = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(png[at])) << 24) |
           (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[at + 2])) << 8) |
           std::uint32_t(std::uint8_t(png[at + 3]));
  };
  const std::uint32_t width = word(16), height = word(20);
  if (width == 0 || height == 0) return std::nullopt;
  return double(width) / double(height);
}

// The schemas 2.1 archives often carry beside their documents, which a 3.0 archive does not
// use; and 3.0's document store, which 2.1 has not (its references move into the topics).
bool leftBehind(const std::string& name, const BcfConvertContext& c, const std::string& schema) {
  if (c.toV3())
    return name == schema || (name.find('/') == std::string::npos && endsWith(name, ".xsd"));
  return name.rfind("documents/", 0) == 0;
}

XmlNode convertedVersion(const XmlNode& version, bool v3) {
  XmlNode out(version.name);
  out.attributes = version.attributes;
  out.setAttribute(QStringLiteral("VersionId"), v3 ? QStringLiteral("3.0") : QStringLiteral("2.1"));
  if (!v3) out.add(QStringLiteral("DetailedVersion"), QStringLiteral("2.1"));
  return out;
}

XmlNode convertedProject(const XmlNode& project, BcfConvertContext& c) {
  XmlNode out(c.toV3() ? QStringLiteral("ProjectInfo") : QStringLiteral("ProjectExtension"));
  out.attributes = project.attributes;
  if (const XmlNode* p = project.child(QStringLiteral("Project"))) {
    XmlNode copy(QStringLiteral("Project"));
    copy.setAttribute(QStringLiteral("ProjectId"), p->attribute(QStringLiteral("ProjectId")));
    if (const XmlNode* name = p->child(QStringLiteral("Name"));
        name != nullptr && !name->text.trimmed().isEmpty())
      copy.add(QStringLiteral("Name"), name->text.trimmed());
    out.children.push_back(std::move(copy));
  } else if (c.toV3()) {  // 3.0 asks for the project
    out.add(QStringLiteral("Project"))
        .setAttribute(QStringLiteral("ProjectId"),
                      QString::fromStdString(stableUuid("project|converted")));
    c.note("the archive names no project; 3.0 asks for one, so it has a new ProjectId");
  }
  if (!c.toV3())
    out.add(QStringLiteral("ExtensionSchema"),
            project.childText(QStringLiteral("ExtensionSchema")));
  return out;
}

/// 3.0's GUIDs are lower case: every Guid attribute, DocumentGuid, and topic folder.
void lowerGuids(XmlNode& node) {
  for (auto& [key, value] : node.attributes)
    if (key == QLatin1String("Guid")) value = value.toLower();
  if (node.name == QLatin1String("DocumentGuid")) node.text = node.text.toLower();
  for (XmlNode& child : node.children) lowerGuids(child);
}

template <typename Map>
Map withLowerFolders(Map&& entries) {
  Map out;
  for (auto& [name, value] : entries) {
    const std::string folder = bcfFolderOf(name);
    const bool topicFolder = folder.size() == 37 && folder.find('/') == 36;
    out.emplace(topicFolder ? QString::fromStdString(folder).toLower().toStdString() +
                                  name.substr(folder.size())
                            : name,
                std::move(value));
  }
  return out;
}

void lowerCaseGuids(BcfArchive& out) {
  for (auto& [name, doc] : out.documents) lowerGuids(doc);
  out.documents = withLowerFolders(std::move(out.documents));
  out.files = withLowerFolders(std::move(out.files));
  for (std::string& f : out.folders)
    if (f.size() == 37) f = QString::fromStdString(f).toLower().toStdString();
}

// Every viewpoint document, converted, with 3.0's aspect ratio from the snapshot it goes with.
void convertViewpoints(BcfConvertContext& c) {
  std::map<std::string, std::string> snapshotOf;  // viewpoint document -> snapshot file
  for (const auto& [name, doc] : c.in.documents)
    if (endsWith(name, "/markup.bcf"))
      for (const XmlNode* entry : markupViewpoints(doc))
        snapshotOf[bcfFolderOf(name) +
                   entry->childText(QStringLiteral("Viewpoint")).trimmed().toStdString()] =
            bcfFolderOf(name) +
            entry->childText(QStringLiteral("Snapshot")).trimmed().toStdString();
  for (const auto& [name, doc] : c.in.documents) {
    if (!endsWith(name, ".bcfv")) continue;
    const auto snapshot = snapshotOf.find(name);
    const auto png = c.in.files.find(
        snapshot != snapshotOf.end() ? snapshot->second : bcfFolderOf(name) + "snapshot.png");
    std::optional<double> aspect;
    if (png != c.in.files.end()) aspect = pngAspect(png->second);
    if (!aspect && c.toV3())
      c.note("3.0 asks each camera for its aspect ratio: where no snapshot gives it, 4:3");
    if (std::optional<XmlNode> converted = convertedViewpoint(doc, aspect.value_or(4.0 / 3.0), c)) {
      c.out.documents[name] = std::move(*converted);
    } else {
      c.droppedViewpoints.insert(name);
      c.note(
          "3.0 asks each viewpoint for a camera: viewpoints without one are left out, their "
          "snapshots kept");
    }
  }
}

void convertExtensions(BcfConvertContext& c) {
  const std::optional<BcfExtensionLists> given = bcfExtensionsOf(c.in);
  if (!given && !c.toV3()) return;  // neither version's archive then limits any value
  BcfExtensionLists lists = given.value_or(BcfExtensionLists{});
  // A 2.1 archive without an extension schema allows any status, closing ones too.
  if (!given) lists.add("TopicStatuses", "Closed");
  const bool withUsers = lists.find("Users") != nullptr;
  lists.addAll(bcfValuesUsed(c.out, withUsers));
  setBcfExtensions(c.out, lists, c.to);
}

}  // namespace

BcfVersion bcfVersionOf(const BcfArchive& archive) {
  return archive.versionId.rfind("3.", 0) == 0 ? BcfVersion::V3_0 : BcfVersion::V2_1;
}

BcfConversion convertBcf(const BcfArchive& archive, BcfVersion version, Bcf3Colouring colouring) {
  BcfConversion result;
  if (bcfVersionOf(archive) == version) {
    result.archive = archive;
    return result;
  }
  BcfArchive& out = result.archive;
  BcfConvertContext c{
      archive, out, version, colouring, result.notes, {}, XmlNode(QStringLiteral("Documents"))};
  out.versionId = c.toV3() ? "3.0" : "2.1";
  std::string schema;
  if (const auto p = archive.documents.find("project.bcfp"); p != archive.documents.end())
    schema = p->second.childText(QStringLiteral("ExtensionSchema")).toStdString();
  for (const auto& [name, bytes] : archive.files)
    if (!leftBehind(name, c, schema)) out.files[name] = bytes;
  for (const std::string& f : archive.folders)
    if (f != "documents/") out.folders.push_back(f);
  convertViewpoints(c);
  for (const auto& [name, doc] : archive.documents) {
    if (name == "bcf.version") {
      out.documents[name] = convertedVersion(doc, c.toV3());
    } else if (name == "project.bcfp") {
      out.documents[name] = convertedProject(doc, c);
    } else if (endsWith(name, "/markup.bcf")) {
      out.documents[name] = convertedMarkup(doc, bcfFolderOf(name), c);
    } else if (name != "extensions.xml" && name != "documents.xml" && !endsWith(name, ".bcfv")) {
      out.documents[name] = doc;
    }
  }
  if (c.toV3() && !c.documentList.children.empty()) {
    XmlNode info(QStringLiteral("DocumentInfo"));
    info.children.push_back(std::move(c.documentList));
    out.documents["documents.xml"] = std::move(info);
    out.folders.emplace_back("documents/");
  }
  convertExtensions(c);
  if (c.toV3()) lowerCaseGuids(out);
  out.topics = bcfTopicsOf(out);
  return result;
}

}  // namespace plumb
