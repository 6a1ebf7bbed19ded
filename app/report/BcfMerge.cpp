#include "report/BcfMerge.h"

#include <QDateTime>
#include <algorithm>
#include <set>

#include "headset/common/Error.h"
#include "report/BcfConvert.h"
#include "report/BcfExtensions.h"

namespace plumb {
namespace {

bool isTopicEntry(const std::string& name, std::string& folder) {
  const auto slash = name.find('/');
  if (slash == std::string::npos || name.rfind("documents/", 0) == 0) return false;
  folder = name.substr(0, slash + 1);
  return true;
}

QDateTime dateOf(const QString& text) {
  return QDateTime::fromString(text.trimmed(), Qt::ISODateWithMs);
}

/// Removes and returns the children named `item` of `markup` (2.1) or of Topic > `list` (3.0).
std::vector<XmlNode> take(XmlNode& markup, bool v3, const char* list, const char* item) {
  XmlNode* parent = &markup;
  if (v3) {
    XmlNode* topic = markup.child(QStringLiteral("Topic"));
    parent = nullptr;
    if (topic != nullptr)
      for (XmlNode& c : topic->children)
        if (c.name == QLatin1String(list)) parent = &c;
    if (parent == nullptr) return {};
  }
  std::vector<XmlNode> taken, kept;
  for (XmlNode& c : parent->children)
    (c.name == QLatin1String(item) ? taken : kept).push_back(std::move(c));
  parent->children = std::move(kept);
  if (v3 && parent->children.empty()) {
    XmlNode* topic = markup.child(QStringLiteral("Topic"));
    topic->children.erase(
        std::remove_if(topic->children.begin(), topic->children.end(),
                       [&](const XmlNode& c) { return c.name == QLatin1String(list); }),
        topic->children.end());
  }
  return taken;
}

/// Puts `nodes` back where `take` found them: at the end of Markup (2.1; comments before
/// viewpoints, as the caller orders them) or as Topic > `list` (3.0), after the topic's fields.
void put(XmlNode& markup, bool v3, const char* list, std::vector<XmlNode> nodes) {
  if (nodes.empty()) return;
  if (!v3) {
    std::move(nodes.begin(), nodes.end(), std::back_inserter(markup.children));
    return;
  }
  if (XmlNode* topic = markup.child(QStringLiteral("Topic")))
    topic->add(QLatin1String(list)).children = std::move(nodes);
}

/// The last time a topic changed: its ModifiedDate, its latest comment, its CreationDate.
QDateTime lastChange(const XmlNode& markup) {
  QDateTime last;
  const XmlNode* topic = markup.child(QStringLiteral("Topic"));
  if (topic == nullptr) return last;
  for (const char* field : {"CreationDate", "ModifiedDate"})
    last = std::max(last, dateOf(topic->childText(QLatin1String(field))));
  for (const XmlNode* c : bcfMarkupComments(markup)) {
    last = std::max(last, dateOf(c->childText(QStringLiteral("Date"))));
    last = std::max(last, dateOf(c->childText(QStringLiteral("ModifiedDate"))));
  }
  return last;
}

/// `nodes` with those of `more` whose Guid it lacks.
std::vector<XmlNode> unionByGuid(std::vector<XmlNode> nodes, const std::vector<XmlNode>& more) {
  std::set<QString> have;
  for (const XmlNode& n : nodes) have.insert(n.attribute(QStringLiteral("Guid")).toLower());
  for (const XmlNode& n : more)
    if (have.insert(n.attribute(QStringLiteral("Guid")).toLower()).second) nodes.push_back(n);
  return nodes;
}

struct MergeContext {
  BcfArchive& into;
  bool v3;
};

// A topic both archives hold: the copy changed last, with the other's comments and viewpoints.
void mergeTopic(MergeContext& m, const BcfArchive& from, const std::string& folder) {
  XmlNode mine = m.into.documents.at(folder + "markup.bcf");
  XmlNode theirs = from.documents.at(folder + "markup.bcf");
  const bool theirsNewer = lastChange(theirs) > lastChange(mine);
  XmlNode& base = theirsNewer ? theirs : mine;
  XmlNode& other = theirsNewer ? mine : theirs;
  const char* viewpointItem = m.v3 ? "ViewPoint" : "Viewpoints";
  std::vector<XmlNode> comments = unionByGuid(take(base, m.v3, "Comments", "Comment"),
                                              take(other, m.v3, "Comments", "Comment"));
  std::stable_sort(comments.begin(), comments.end(), [](const XmlNode& a, const XmlNode& b) {
    return dateOf(a.childText(QStringLiteral("Date"))) <
           dateOf(b.childText(QStringLiteral("Date")));
  });
  std::vector<XmlNode> viewpoints = unionByGuid(take(base, m.v3, "Viewpoints", viewpointItem),
                                                take(other, m.v3, "Viewpoints", viewpointItem));
  put(base, m.v3, "Comments", std::move(comments));
  put(base, m.v3, "Viewpoints", std::move(viewpoints));
  m.into.documents[folder + "markup.bcf"] = std::move(base);
  // The other copy's viewpoint documents and snapshots, where this one has none of that name;
  // of one that both have, the newer copy's.
  for (const auto& [name, doc] : from.documents)
    if (name.rfind(folder, 0) == 0 && name != folder + "markup.bcf" &&
        (theirsNewer || m.into.documents.count(name) == 0))
      m.into.documents[name] = doc;
  for (const auto& [name, bytes] : from.files)
    if (name.rfind(folder, 0) == 0 && (theirsNewer || m.into.files.count(name) == 0))
      m.into.files[name] = bytes;
}

void addWholeTopic(MergeContext& m, const BcfArchive& from, const std::string& folder) {
  for (const auto& [name, doc] : from.documents)
    if (name.rfind(folder, 0) == 0) m.into.documents[name] = doc;
  for (const auto& [name, bytes] : from.files)
    if (name.rfind(folder, 0) == 0) m.into.files[name] = bytes;
  if (std::find(m.into.folders.begin(), m.into.folders.end(), folder) == m.into.folders.end())
    m.into.folders.push_back(folder);
}

// 3.0's documents.xml: every document either lists, and the files.
void mergeDocuments(MergeContext& m, const BcfArchive& from) {
  const auto theirs = from.documents.find("documents.xml");
  if (theirs == from.documents.end()) return;
  XmlNode& mine = m.into.documents.try_emplace("documents.xml", theirs->second).first->second;
  const XmlNode* list = theirs->second.child(QStringLiteral("Documents"));
  if (list == nullptr) return;
  XmlNode* myList = nullptr;
  for (XmlNode& c : mine.children)
    if (c.name == QLatin1String("Documents")) myList = &c;
  if (myList == nullptr) myList = &mine.add(QStringLiteral("Documents"));
  myList->children = unionByGuid(myList->children, list->children);
  for (const auto& [name, bytes] : from.files)
    if (name.rfind("documents/", 0) == 0) m.into.files.try_emplace(name, bytes);
  if (std::find(m.into.folders.begin(), m.into.folders.end(), "documents/") == m.into.folders.end())
    m.into.folders.emplace_back("documents/");
}

std::string projectOf(const BcfArchive& a) {
  const auto p = a.documents.find("project.bcfp");
  if (p == a.documents.end()) return {};
  const XmlNode* project = p->second.child(QStringLiteral("Project"));
  return project == nullptr ? std::string()
                            : project->attribute(QStringLiteral("ProjectId")).toStdString();
}

}  // namespace

BcfMergeResult mergeBcf(const std::vector<NamedBcfArchive>& archives, BcfVersion version,
                        Bcf3Colouring colouring) {
  if (archives.empty()) throw Error(ErrorCode::InvalidArgument, "", "no BCF archive to merge");
  BcfMergeResult result;
  std::vector<BcfArchive> converted;
  for (const NamedBcfArchive& a : archives) {
    BcfConversion c = convertBcf(a.archive, version, colouring);
    for (const std::string& n : c.notes) result.notes.push_back(a.name + ": " + n);
    converted.push_back(std::move(c.archive));
  }
  result.archive = converted.front();
  MergeContext m{result.archive, version == BcfVersion::V3_0};
  std::optional<BcfExtensionLists> extensions = bcfExtensionsOf(result.archive);
  for (std::size_t k = 1; k < converted.size(); ++k) {
    const BcfArchive& from = converted[k];
    if (projectOf(from) != projectOf(result.archive))
      result.notes.push_back(archives[k].name + " is of another project (" + projectOf(from) +
                             "); its topics are merged all the same");
    std::set<std::string> folders;
    for (const auto& [name, doc] : from.documents)
      if (std::string folder; isTopicEntry(name, folder) && name == folder + "markup.bcf")
        folders.insert(folder);
    for (const std::string& folder : folders) {
      if (result.archive.documents.count(folder + "markup.bcf") == 0) {
        addWholeTopic(m, from, folder);
      } else {
        mergeTopic(m, from, folder);
        ++result.topicsInSeveral;
      }
    }
    mergeDocuments(m, from);
    if (const std::optional<BcfExtensionLists> more = bcfExtensionsOf(from)) {
      if (!extensions) extensions = BcfExtensionLists{};
      extensions->addAll(*more);
    }
  }
  if (extensions) setBcfExtensions(result.archive, *extensions, version);
  result.archive.topics = bcfTopicsOf(result.archive);
  return result;
}

}  // namespace plumb
