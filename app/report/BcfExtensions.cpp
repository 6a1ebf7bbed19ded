#include "report/BcfExtensions.h"

#include <algorithm>

#include "headset/common/Error.h"

namespace plumb {
namespace {

QString q(const std::string& text) {
  return QString::fromStdString(text);
}

/// An element's name without its namespace prefix ("xs:enumeration" -> "enumeration").
QString localName(const QString& name) {
  const int colon = name.indexOf(QLatin1Char(':'));
  return colon < 0 ? name : name.mid(colon + 1);
}

void collectEnumerations(const XmlNode& node, BcfExtensionLists& lists) {
  for (const XmlNode& c : node.children) {
    if (localName(c.name) != QLatin1String("simpleType")) {
      collectEnumerations(c, lists);  // the types sit in xs:redefine
      continue;
    }
    const std::string type = c.attribute(QStringLiteral("name")).toStdString();
    const auto kind = std::find_if(bcfExtensionKinds().begin(), bcfExtensionKinds().end(),
                                   [&](const BcfExtensionKind& k) { return type == k.type; });
    if (kind == bcfExtensionKinds().end()) continue;
    for (const XmlNode& restriction : c.children)
      for (const XmlNode& e : restriction.children)
        if (localName(e.name) == QLatin1String("enumeration"))
          lists.add(kind->list, e.attribute(QStringLiteral("value")).toStdString());
  }
}

/// The name of a 2.1 archive's extension schema: project.bcfp's ExtensionSchema, when the
/// archive holds that file, else "extensions.xsd".
std::string extensionSchemaName(const BcfArchive& archive) {
  if (const auto p = archive.documents.find("project.bcfp"); p != archive.documents.end()) {
    std::string named = p->second.childText(QStringLiteral("ExtensionSchema")).toStdString();
    if (!named.empty() && archive.files.count(named) > 0) return named;
  }
  return "extensions.xsd";
}

XmlNode extensionsXml(const BcfExtensionLists& lists) {
  XmlNode root(QStringLiteral("Extensions"));
  for (const BcfExtensionKind& k : bcfExtensionKinds())
    if (const std::vector<std::string>* values = lists.find(k.list)) {
      XmlNode& list = root.add(QLatin1String(k.list));
      for (const std::string& v : *values) list.add(QLatin1String(k.item), q(v));
    }
  return root;
}

// 2.1's form: markup.xsd's simple types redefined with enumerations, as the standard's sample.
XmlNode extensionSchema(const BcfExtensionLists& lists) {
  XmlNode schema(QStringLiteral("xs:schema"));
  schema.setAttribute(QStringLiteral("xmlns:xs"),
                      QStringLiteral("http://www.w3.org/2001/XMLSchema"));
  XmlNode& redefine = schema.add(QStringLiteral("xs:redefine"));
  redefine.setAttribute(QStringLiteral("schemaLocation"), QStringLiteral("markup.xsd"));
  for (const BcfExtensionKind& k : bcfExtensionKinds()) {
    const std::vector<std::string>* values = lists.find(k.list);
    if (values == nullptr) continue;
    XmlNode& type = redefine.add(QStringLiteral("xs:simpleType"));
    type.setAttribute(QStringLiteral("name"), QLatin1String(k.type));
    XmlNode& restriction = type.add(QStringLiteral("xs:restriction"));
    restriction.setAttribute(QStringLiteral("base"), QLatin1String(k.type));
    for (const std::string& v : *values)
      restriction.add(QStringLiteral("xs:enumeration")).setAttribute(QStringLiteral("value"), q(v));
  }
  return schema;
}

void usedInTopic(const XmlNode& markup, bool withUsers, BcfExtensionLists& used) {
  const XmlNode* topic = markup.child(QStringLiteral("Topic"));
  if (topic == nullptr) return;
  const auto text = [](const XmlNode& n, const char* name) {
    return n.childText(QLatin1String(name)).trimmed().toStdString();
  };
  used.add("TopicTypes", topic->attribute(QStringLiteral("TopicType")).toStdString());
  used.add("TopicStatuses", topic->attribute(QStringLiteral("TopicStatus")).toStdString());
  used.add("Priorities", text(*topic, "Priority"));
  used.add("Stages", text(*topic, "Stage"));
  for (const XmlNode* l : topic->childrenNamed(QStringLiteral("Labels"))) {
    used.add("TopicLabels", l->text.trimmed().toStdString());  // 2.1: one label each
    for (const XmlNode* label : l->childrenNamed(QStringLiteral("Label")))
      used.add("TopicLabels", label->text.trimmed().toStdString());
  }
  if (const XmlNode* snippet = topic->child(QStringLiteral("BimSnippet")))
    used.add("SnippetTypes", snippet->attribute(QStringLiteral("SnippetType")).toStdString());
  if (!withUsers) return;
  for (const char* who : {"CreationAuthor", "ModifiedAuthor", "AssignedTo"})
    used.add("Users", text(*topic, who));
  for (const XmlNode* c : bcfMarkupComments(markup))
    for (const char* who : {"Author", "ModifiedAuthor"}) used.add("Users", text(*c, who));
}

}  // namespace

const std::vector<BcfExtensionKind>& bcfExtensionKinds() {
  static const std::vector<BcfExtensionKind> kinds = {
      {"TopicTypes", "TopicType", "TopicType"},
      {"TopicStatuses", "TopicStatus", "TopicStatus"},
      {"Priorities", "Priority", "Priority"},
      {"TopicLabels", "TopicLabel", "TopicLabel"},
      {"Users", "User", "UserIdType"},
      {"SnippetTypes", "SnippetType", "SnippetType"},
      {"Stages", "Stage", "Stage"}};
  return kinds;
}

const std::vector<std::string>* BcfExtensionLists::find(const std::string& list) const {
  for (const auto& [name, values] : lists)
    if (name == list) return &values;
  return nullptr;
}

void BcfExtensionLists::add(const std::string& list, const std::string& value) {
  if (value.empty()) return;
  for (auto& [name, values] : lists)
    if (name == list) {
      if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
      return;
    }
  // A new list goes before the first list the schema puts after it.
  const auto& kinds = bcfExtensionKinds();
  const auto rank = [&](const std::string& name) {
    return std::find_if(kinds.begin(), kinds.end(),
                        [&](const BcfExtensionKind& k) { return name == k.list; }) -
           kinds.begin();
  };
  const auto at = std::find_if(lists.begin(), lists.end(),
                               [&](const auto& l) { return rank(l.first) > rank(list); });
  lists.insert(at, {list, {value}});
}

void BcfExtensionLists::addAll(const BcfExtensionLists& other) {
  for (const auto& [name, values] : other.lists)
    for (const std::string& v : values) add(name, v);
}

std::optional<BcfExtensionLists> bcfExtensionsOf(const BcfArchive& archive) {
  BcfExtensionLists lists;
  if (const auto doc = archive.documents.find("extensions.xml"); doc != archive.documents.end()) {
    for (const BcfExtensionKind& k : bcfExtensionKinds())
      if (const XmlNode* list = doc->second.child(QLatin1String(k.list)))
        for (const XmlNode* v : list->childrenNamed(QLatin1String(k.item)))
          lists.add(k.list, v->text.trimmed().toStdString());
    return lists;
  }
  const std::string schema = extensionSchemaName(archive);
  const auto xsd = archive.files.find(schema);
  if (xsd == archive.files.end()) return std::nullopt;
  collectEnumerations(parseXml(xsd->second, schema), lists);
  return lists;
}

void setBcfExtensions(BcfArchive& archive, const BcfExtensionLists& lists, BcfVersion version) {
  if (version == BcfVersion::V3_0) {
    archive.documents["extensions.xml"] = extensionsXml(lists);
    return;
  }
  const std::string schema = extensionSchemaName(archive);
  archive.files[schema] = writeXml(extensionSchema(lists));
  if (const auto p = archive.documents.find("project.bcfp"); p != archive.documents.end()) {
    for (XmlNode& c : p->second.children)
      if (c.name == QLatin1String("ExtensionSchema")) c.text = q(schema);
  }
}

BcfExtensionLists bcfValuesUsed(const BcfArchive& archive, bool withUsers) {
  BcfExtensionLists used;
  for (const auto& [name, doc] : archive.documents)
    if (name.size() > 11 && name.compare(name.size() - 11, 11, "/markup.bcf") == 0)
      usedInTopic(doc, withUsers, used);
  return used;
}

}  // namespace plumb
