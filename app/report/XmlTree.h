#pragma once
// A small XML element tree: element names, attributes in document order, the text of leaf
// elements, and children. Enough for BCF, whose documents have no mixed content; comments and
// processing instructions are not kept.

#include <QString>
#include <string>
#include <utility>
#include <vector>

namespace plumb {

struct XmlNode {
  QString name;  ///< Qualified name, as written ("xsi:noNamespaceSchemaLocation" stays so).
  std::vector<std::pair<QString, QString>> attributes;
  QString text;  ///< Of a leaf element.
  std::vector<XmlNode> children;

  XmlNode() = default;
  explicit XmlNode(QString elementName, QString leafText = {})
      : name(std::move(elementName)), text(std::move(leafText)) {}
  /// Appends a child and returns it.
  XmlNode& add(const QString& childName, const QString& leafText = {});
  XmlNode& setAttribute(const QString& key, const QString& value);
  QString attribute(const QString& key) const;
  const XmlNode* child(const QString& childName) const;  ///< The first so named, or nullptr.
  XmlNode* child(const QString& childName);
  std::vector<const XmlNode*> childrenNamed(const QString& childName) const;
  QString childText(const QString& childName) const;
  bool operator==(const XmlNode& other) const;
  bool operator!=(const XmlNode& other) const { return !(*this == other); }
};

/// Throws Error(FileUnreadable, path, "line L: ...") on malformed XML.
XmlNode parseXml(const std::string& bytes, const std::string& path);
/// UTF-8, with an XML declaration, indented.
std::string writeXml(const XmlNode& root);

}  // namespace plumb
