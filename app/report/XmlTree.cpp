#include "report/XmlTree.h"

#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include "headset/common/Error.h"

namespace plumb {

XmlNode& XmlNode::add(const QString& childName, const QString& leafText) {
  children.emplace_back(childName, leafText);
  return children.back();
}

XmlNode& XmlNode::setAttribute(const QString& key, const QString& value) {
  for (auto& [k, v] : attributes)
    if (k == key) {
      v = value;
      return *this;
    }
  attributes.emplace_back(key, value);
  return *this;
}

QString XmlNode::attribute(const QString& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return {};
}

const XmlNode* XmlNode::child(const QString& childName) const {
  for (const XmlNode& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

XmlNode* XmlNode::child(const QString& childName) {
  for (XmlNode& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

std::vector<const XmlNode*> XmlNode::childrenNamed(const QString& childName) const {
  std::vector<const XmlNode*> out;
  for (const XmlNode& c : children)
    if (c.name == childName) out.push_back(&c);
  return out;
}

QString XmlNode::childText(const QString& childName) const {
  const XmlNode* c = child(childName);
  return c != nullptr ? c->text : QString();
}

bool XmlNode::operator==(const XmlNode& other) const {
  return name == other.name && attributes == other.attributes && text == other.text &&
         children == other.children;
}

XmlNode parseXml(const std::string& bytes, const std::string& path) {
  QXmlStreamReader reader(QByteArray::fromRawData(bytes.data(), int(bytes.size())));
  reader.setNamespaceProcessing(false);
  std::vector<XmlNode> stack;
  XmlNode root;
  bool haveRoot = false;
  while (!reader.atEnd()) {
    switch (reader.readNext()) {
      case QXmlStreamReader::StartElement: {
        XmlNode node(reader.qualifiedName().toString());
        for (const QXmlStreamAttribute& a : reader.attributes())
          node.attributes.emplace_back(a.qualifiedName().toString(), a.value().toString());
        stack.push_back(std::move(node));
        break;
      }
      case QXmlStreamReader::Characters:
        if (!stack.empty()) stack.back().text += reader.text();
        break;
      case QXmlStreamReader::EndElement: {
        XmlNode done = std::move(stack.back());
        stack.pop_back();
        // Text only counts in leaves, and a leaf holding only layout whitespace is empty.
        if (!done.children.empty() || done.text.trimmed().isEmpty()) done.text.clear();
        if (stack.empty()) {
          root = std::move(done);
          haveRoot = true;
        } else {
          stack.back().children.push_back(std::move(done));
        }
        break;
      }
      default:
        break;
    }
  }
  if (reader.hasError())
    throw Error(
        ErrorCode::FileUnreadable, path,
        "line " + std::to_string(reader.lineNumber()) + ": " + reader.errorString().toStdString());
  if (!haveRoot) throw Error(ErrorCode::FileUnreadable, path, "no XML element");
  return root;
}

namespace {

void writeNode(QXmlStreamWriter& w, const XmlNode& node) {
  w.writeStartElement(node.name);
  for (const auto& [k, v] : node.attributes) w.writeAttribute(k, v);
  if (node.children.empty()) {
    if (!node.text.isEmpty()) w.writeCharacters(node.text);
  } else {
    for (const XmlNode& c : node.children) writeNode(w, c);
  }
  w.writeEndElement();
}

}  // namespace

std::string writeXml(const XmlNode& root) {
  QByteArray out;
  QXmlStreamWriter w(&out);
  w.setAutoFormatting(true);
  w.setAutoFormattingIndent(2);
  w.writeStartDocument();
  writeNode(w, root);
  w.writeEndDocument();
  return out.toStdString();
}

}  // namespace plumb
