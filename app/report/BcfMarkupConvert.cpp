// BCF markups from one version to the other (see BcfConvertParts.h). Both schemas give a
// topic's fields in one order; 2.1 repeats list elements where 3.0 wraps them, and keeps the
// comments and viewpoints in Markup where 3.0 keeps them in Topic.

#include <algorithm>
#include <iterator>

#include "report/BcfConvertParts.h"

namespace plumb {
namespace {

using Nodes = std::vector<const XmlNode*>;

bool blank(const XmlNode* n) {
  return n == nullptr || n->text.trimmed().isEmpty();
}

QString latin(const char* text) {
  return QLatin1String(text);
}

/// `n` with attribute `from` renamed `to` (2.1's isExternal is 3.0's IsExternal).
XmlNode renamedAttribute(XmlNode n, const char* from, const char* to) {
  for (auto& [key, value] : n.attributes)
    if (key == latin(from)) key = latin(to);
  return n;
}

/// The children of `parent > list` named `item`, or none.
Nodes listItems(const XmlNode& parent, const char* list, const char* item) {
  const XmlNode* l = parent.child(latin(list));
  return l == nullptr ? Nodes{} : l->childrenNamed(latin(item));
}

/// Appends copies of the leaves of `from` named in `names` that hold text.
void copyLeaves(const XmlNode& from, XmlNode& to, std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const XmlNode* leaf = from.child(latin(name)); !blank(leaf)) to.add(leaf->name, leaf->text);
}

/// Notes each child of `node` whose name is not in `known`: it has no place in the target.
void noteUnknown(const XmlNode& node, std::initializer_list<const char*> known, const char* where,
                 BcfConvertContext& c) {
  for (const XmlNode& child : node.children)
    if (std::none_of(known.begin(), known.end(),
                     [&](const char* k) { return child.name == QLatin1String(k); }))
      c.note(std::string(where) + "' " + child.name.toStdString() + " (not in BCF " +
             (c.toV3() ? "3.0" : "2.1") + "'s schema) is left out");
}

// A topic's fields, in the order both versions give them. A list is a repeated element in 2.1
// (`name`) and `list3 > item3` in 3.0. A required field without a value is written as `fill`.
struct TopicField {
  const char* name;
  const char* list3 = nullptr;
  const char* item3 = nullptr;
  const char* fill = nullptr;
};
const TopicField kTopicFields[] = {{"ReferenceLink", "ReferenceLinks", "ReferenceLink"},
                                   {"Title", nullptr, nullptr, "(untitled)"},
                                   {"Priority"},
                                   {"Index"},
                                   {"Labels", "Labels", "Label"},
                                   {"CreationDate", nullptr, nullptr, "1970-01-01T00:00:00Z"},
                                   {"CreationAuthor", nullptr, nullptr, "unknown"},
                                   {"ModifiedDate"},
                                   {"ModifiedAuthor"},
                                   {"DueDate"},
                                   {"AssignedTo"},
                                   {"Stage"},
                                   {"Description"},
                                   {"BimSnippet"},
                                   {"DocumentReference", "DocumentReferences", "DocumentReference"},
                                   {"RelatedTopic", "RelatedTopics", "RelatedTopic"}};

/// The resolved path of `reference`, relative to topic folder `folder` ("../model.ifc").
std::string resolved(const std::string& folder, const std::string& reference) {
  std::vector<std::string> parts;
  std::string path = folder + reference, part;
  for (std::size_t at = 0; at <= path.size(); ++at) {
    if (at < path.size() && path[at] != '/') {
      part += path[at];
      continue;
    }
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    part.clear();
  }
  std::string joined;
  for (const std::string& p : parts) joined += (joined.empty() ? "" : "/") + p;
  return joined;
}

// 2.1 names a document by its path (inside the archive, or a URL when isExternal); 3.0 by a
// Url, or the Guid of an entry in documents.xml whose file is documents/<guid>.
XmlNode documentReferenceTo3(const XmlNode& ref, const std::string& folder, BcfConvertContext& c) {
  const std::string target =
      ref.childText(QStringLiteral("ReferencedDocument")).trimmed().toStdString();
  XmlNode out(QStringLiteral("DocumentReference"));
  const QString guid = ref.attribute(QStringLiteral("Guid"));
  out.setAttribute(
      QStringLiteral("Guid"),
      guid.isEmpty() ? QString::fromStdString(stableUuid(folder + "|" + target)) : guid);
  const bool external = ref.attribute(QStringLiteral("isExternal")) == QLatin1String("true");
  const std::string path = resolved(folder, target);
  if (target.empty()) {
  } else if (external) {
    out.add(QStringLiteral("Url"), QString::fromStdString(target));
  } else if (const auto file = c.in.files.find(path); file != c.in.files.end()) {
    const std::string document = stableUuid("document|" + path);
    c.out.files["documents/" + document] = file->second;
    XmlNode& entry = c.documentList.add(QStringLiteral("Document"));
    entry.setAttribute(QStringLiteral("Guid"), QString::fromStdString(document));
    entry.add(QStringLiteral("Filename"), QString::fromStdString(path.substr(path.rfind('/') + 1)));
    out.add(QStringLiteral("DocumentGuid"), QString::fromStdString(document));
  } else {
    c.note("document '" + target + "' of topic " + folder +
           " is not in the archive: its reference keeps only its description");
  }
  copyLeaves(ref, out, {"Description"});
  return out;
}

XmlNode documentReferenceTo2(const XmlNode& ref, const std::string& folder, BcfConvertContext& c) {
  XmlNode out(QStringLiteral("DocumentReference"));
  out.setAttribute(QStringLiteral("Guid"), ref.attribute(QStringLiteral("Guid")));
  const QString url = ref.childText(QStringLiteral("Url")).trimmed();
  const std::string document =
      ref.childText(QStringLiteral("DocumentGuid")).trimmed().toLower().toStdString();
  std::string filename;
  if (const auto list = c.in.documents.find("documents.xml"); list != c.in.documents.end())
    if (const XmlNode* documents = list->second.child(QStringLiteral("Documents")))
      for (const XmlNode* d : documents->childrenNamed(QStringLiteral("Document")))
        if (d->attribute(QStringLiteral("Guid")).toLower().toStdString() == document)
          filename = d->childText(QStringLiteral("Filename")).trimmed().toStdString();
  const auto file = c.in.files.find("documents/" + document);
  if (!url.isEmpty()) {
    out.setAttribute(QStringLiteral("isExternal"), QStringLiteral("true"));
    out.add(QStringLiteral("ReferencedDocument"), url);
  } else if (!document.empty() && file != c.in.files.end()) {
    if (filename.empty()) filename = document;
    c.out.files[folder + filename] = file->second;  // 2.1 finds it beside the markup
    out.setAttribute(QStringLiteral("isExternal"), QStringLiteral("false"));
    out.add(QStringLiteral("ReferencedDocument"), QString::fromStdString(filename));
  } else if (!document.empty()) {
    c.note("document " + document + " of topic " + folder +
           " is not in the archive: its reference keeps only its description");
  }
  copyLeaves(ref, out, {"Description"});
  return out;
}

/// A topic field's item in the target version.
XmlNode convertedItem(const TopicField& f, const XmlNode& item, const std::string& folder,
                      BcfConvertContext& c) {
  const std::string name = f.name;
  if (name == "DocumentReference")
    return c.toV3() ? documentReferenceTo3(item, folder, c) : documentReferenceTo2(item, folder, c);
  if (name == "BimSnippet")
    return c.toV3() ? renamedAttribute(item, "isExternal", "IsExternal")
                    : renamedAttribute(item, "IsExternal", "isExternal");
  XmlNode out = item;
  out.name = latin(c.toV3() && f.item3 != nullptr ? f.item3 : f.name);
  return out;
}

XmlNode convertedTopic(const XmlNode& topic, const std::string& folder, BcfConvertContext& c) {
  XmlNode out(QStringLiteral("Topic"));
  for (const auto& [key, value] : topic.attributes) {
    if (!c.toV3() && key == QLatin1String("ServerAssignedId")) {
      c.note("2.1 has no ServerAssignedId: the trackers' topic numbers are left out");
      continue;
    }
    out.attributes.emplace_back(key, value);
  }
  if (c.toV3())
    for (const char* required : {"TopicType", "TopicStatus"})
      if (out.attribute(latin(required)).trimmed().isEmpty()) {
        out.setAttribute(latin(required), QStringLiteral("Unknown"));
        c.note(std::string("3.0 asks every topic for a ") + required +
               ": topics without one have 'Unknown'");
      }
  for (const XmlNode& child : topic.children) {
    const bool known =
        child.name == QLatin1String("Comments") || child.name == QLatin1String("Viewpoints") ||
        std::any_of(std::begin(kTopicFields), std::end(kTopicFields), [&](const TopicField& f) {
          return child.name == latin(f.name) ||
                 (f.list3 != nullptr && child.name == latin(f.list3));
        });
    if (!known)
      c.note("topics' " + child.name.toStdString() + " (not in BCF " + (c.toV3() ? "3.0" : "2.1") +
             "'s schema) is left out");
  }
  for (const TopicField& f : kTopicFields) {
    const bool fromV3 = !c.toV3();
    Nodes items = fromV3 && f.list3 != nullptr ? listItems(topic, f.list3, f.item3)
                                               : topic.childrenNamed(latin(f.name));
    items.erase(std::remove_if(items.begin(), items.end(),
                               [](const XmlNode* n) {
                                 return n->children.empty() && n->attributes.empty() && blank(n);
                               }),
                items.end());
    if (items.empty() && f.fill != nullptr) {
      out.add(latin(f.name), latin(f.fill));
      c.note("topic " + folder + " had no " + f.name + "; written as '" + f.fill + "'");
      continue;
    }
    if (items.empty()) continue;
    XmlNode* into = &out;
    if (c.toV3() && f.list3 != nullptr) into = &out.add(latin(f.list3));
    for (const XmlNode* item : items) into->children.push_back(convertedItem(f, *item, folder, c));
  }
  return out;
}

XmlNode convertedComment(const XmlNode& comment, BcfConvertContext& c) {
  XmlNode out(QStringLiteral("Comment"));
  out.setAttribute(QStringLiteral("Guid"), comment.attribute(QStringLiteral("Guid")));
  copyLeaves(comment, out, {"Date", "Author", "Comment"});
  if (out.child(QStringLiteral("Author")) == nullptr)
    out.children.insert(out.children.begin() + (out.child(QStringLiteral("Date")) ? 1 : 0),
                        XmlNode(QStringLiteral("Author"), QStringLiteral("unknown")));
  if (!c.toV3() && out.child(QStringLiteral("Comment")) == nullptr)
    out.add(QStringLiteral("Comment"));  // 2.1 asks for the text, if empty
  if (const XmlNode* viewpoint = comment.child(QStringLiteral("Viewpoint")))
    out.children.push_back(*viewpoint);
  copyLeaves(comment, out, {"ModifiedDate", "ModifiedAuthor"});
  noteUnknown(comment, {"Date", "Author", "Comment", "Viewpoint", "ModifiedDate", "ModifiedAuthor"},
              "comments", c);
  return out;
}

XmlNode convertedViewpointEntry(const XmlNode& entry, const std::string& folder,
                                BcfConvertContext& c) {
  XmlNode out(c.toV3() ? QStringLiteral("ViewPoint") : QStringLiteral("Viewpoints"));
  out.setAttribute(QStringLiteral("Guid"), entry.attribute(QStringLiteral("Guid")));
  const XmlNode* file = entry.child(QStringLiteral("Viewpoint"));
  if (!blank(file) && c.droppedViewpoints.count(folder + file->text.trimmed().toStdString()) == 0)
    out.add(QStringLiteral("Viewpoint"), file->text);
  copyLeaves(entry, out, {"Snapshot", "Index"});
  return out;
}

XmlNode convertedHeader(const XmlNode& header, BcfConvertContext& c) {
  const Nodes files =
      c.toV3() ? header.childrenNamed(QStringLiteral("File")) : listItems(header, "Files", "File");
  XmlNode out(QStringLiteral("Header"));
  XmlNode* into = c.toV3() ? &out.add(QStringLiteral("Files")) : &out;
  for (const XmlNode* f : files) {
    XmlNode file(QStringLiteral("File"));
    file.attributes = (c.toV3() ? renamedAttribute(*f, "isExternal", "IsExternal")
                                : renamedAttribute(*f, "IsExternal", "isExternal"))
                          .attributes;
    copyLeaves(*f, file, {"Filename", "Date", "Reference"});
    into->children.push_back(std::move(file));
  }
  return out;
}

}  // namespace

std::vector<const XmlNode*> markupViewpoints(const XmlNode& markup) {
  Nodes entries = markup.childrenNamed(QStringLiteral("Viewpoints"));
  if (const XmlNode* topic = markup.child(QStringLiteral("Topic")))
    for (const XmlNode* e : listItems(*topic, "Viewpoints", "ViewPoint")) entries.push_back(e);
  return entries;
}

XmlNode convertedMarkup(const XmlNode& markup, const std::string& folder, BcfConvertContext& c) {
  XmlNode out(markup.name);
  out.attributes = markup.attributes;
  if (const XmlNode* header = markup.child(QStringLiteral("Header"))) {
    XmlNode converted = convertedHeader(*header, c);
    if (!converted.children.empty() && !(c.toV3() && converted.children[0].children.empty()))
      out.children.push_back(std::move(converted));  // 2.1 asks a header for a file
  }
  const XmlNode* topic = markup.child(QStringLiteral("Topic"));
  if (topic == nullptr) return out;
  out.children.push_back(convertedTopic(*topic, folder, c));
  std::vector<XmlNode> comments, viewpoints;
  for (const XmlNode* comment : c.toV3() ? markup.childrenNamed(QStringLiteral("Comment"))
                                         : listItems(*topic, "Comments", "Comment"))
    comments.push_back(convertedComment(*comment, c));
  for (const XmlNode* entry : markupViewpoints(markup))
    viewpoints.push_back(convertedViewpointEntry(*entry, folder, c));
  if (!c.toV3()) {  // Markup > Comment*, Viewpoints*
    for (std::vector<XmlNode>* list : {&comments, &viewpoints})
      std::move(list->begin(), list->end(), std::back_inserter(out.children));
    return out;
  }
  XmlNode& t = out.children.back();  // Topic > Comments, Viewpoints
  if (!comments.empty()) t.add(QStringLiteral("Comments")).children = std::move(comments);
  if (!viewpoints.empty()) t.add(QStringLiteral("Viewpoints")).children = std::move(viewpoints);
  return out;
}

void BcfConvertContext::note(const std::string& text) {
  if (std::find(notes.begin(), notes.end(), text) == notes.end()) notes.push_back(text);
}

}  // namespace plumb
