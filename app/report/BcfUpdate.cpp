#include "report/BcfUpdate.h"

#include <QString>
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "desktop/deviation/ElementReview.h"
#include "report/BcfExtensions.h"

namespace plumb {
namespace {

QString q(const std::string& text) {
  return QString::fromStdString(text);
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1000);
  return text;
}

/// Inserts `child` into `parent` before the first child named in `later` (the elements the
/// schema puts after it), else last; returns it.
XmlNode& insertBefore(XmlNode& parent, XmlNode child, const std::vector<const char*>& later) {
  const auto at =
      std::find_if(parent.children.begin(), parent.children.end(), [&](const XmlNode& c) {
        return std::any_of(later.begin(), later.end(),
                           [&](const char* name) { return c.name == QLatin1String(name); });
      });
  return *parent.children.insert(at, std::move(child));
}

/// The child named `name`, made where the schema wants it when there is none.
XmlNode& childMade(XmlNode& parent, const char* name, const std::vector<const char*>& later) {
  for (XmlNode& c : parent.children)
    if (c.name == QLatin1String(name)) return c;
  return insertBefore(parent, XmlNode(QLatin1String(name)), later);
}

// A Topic's children that come after its Labels (markup.xsd, 2.1 and 3.0).
const std::vector<const char*> kAfterLabels = {
    "CreationDate",       "CreationAuthor", "ModifiedDate",  "ModifiedAuthor", "DueDate",
    "AssignedTo",         "Stage",          "Description",   "BimSnippet",     "DocumentReference",
    "DocumentReferences", "RelatedTopic",   "RelatedTopics", "Comments",       "Viewpoints"};

void addComment(XmlNode& markup, bool v3, const std::string& guid, const std::string& date,
                const std::string& author, const std::string& text) {
  XmlNode comment(QStringLiteral("Comment"));
  comment.setAttribute(QStringLiteral("Guid"), q(guid));
  comment.add(QStringLiteral("Date"), q(date));
  comment.add(QStringLiteral("Author"), q(author));
  comment.add(QStringLiteral("Comment"), q(text));
  XmlNode* topic = markup.child(QStringLiteral("Topic"));
  if (topic == nullptr) return;
  if (v3) {  // Topic > Comments > Comment, before Viewpoints
    childMade(*topic, "Comments", {"Viewpoints"}).children.push_back(std::move(comment));
  } else {  // Markup > Comment, after Topic and the comments before it
    insertBefore(markup, std::move(comment), {"Viewpoints"});
  }
}

void addLabel(XmlNode& topic, bool v3, const std::string& label) {
  if (v3) {
    XmlNode& labels = childMade(topic, "Labels", kAfterLabels);
    for (const XmlNode& l : labels.children)
      if (l.text == q(label)) return;
    labels.add(QStringLiteral("Label"), q(label));
    return;
  }
  for (const XmlNode& c : topic.children)
    if (c.name == QLatin1String("Labels") && c.text == q(label)) return;
  insertBefore(topic, XmlNode(QStringLiteral("Labels"), q(label)), kAfterLabels);
}

/// A 3.0 archive's extensions list `value` under `list` (TopicTypes, TopicStatuses or
/// TopicLabels), the list made in schema order when there is none.
void listInExtensions(BcfArchive& archive, const char* list, const char* item,
                      const std::string& value) {
  const auto doc = archive.documents.find("extensions.xml");
  if (doc == archive.documents.end()) return;
  // Extensions' lists in schema order: a list made anew goes before those after it.
  const std::vector<BcfExtensionKind>& kinds = bcfExtensionKinds();
  const auto mine = std::find_if(kinds.begin(), kinds.end(), [&](const BcfExtensionKind& k) {
    return QLatin1String(k.list) == QLatin1String(list);
  });
  std::vector<const char*> later;
  for (auto k = mine == kinds.end() ? kinds.end() : mine + 1; k != kinds.end(); ++k)
    later.push_back(k->list);
  XmlNode* values = &childMade(doc->second, list, later);
  for (const XmlNode& v : values->children)
    if (v.text == q(value)) return;
  values->add(QLatin1String(item), q(value));
}

std::string figures(const ElementReview& r) {
  if (r.status == ElementStatus::Missing)
    return std::to_string(r.expectedRays ? 100 * r.throughRays / r.expectedRays : 0) +
           " % of its sight lines pass through where it should be";
  return "position " + mm(r.positionDeviationM) + " (tolerance " + mm(r.toleranceM) +
         "), median |d| " + mm(r.figures.medianAbsM);
}

/// The model element a topic selects first.
std::optional<std::size_t> elementIndex(const ReviewOutcome& review,
                                        const std::vector<std::string>& ifcGuids) {
  if (ifcGuids.empty()) return std::nullopt;
  for (std::size_t e = 0; e < review.model.elements.size(); ++e)
    if (review.model.elements[e].globalId == ifcGuids.front()) return e;
  return std::nullopt;
}

}  // namespace

std::string closedStatusOf(const BcfArchive& archive) {
  const std::optional<BcfExtensionLists> extensions = bcfExtensionsOf(archive);
  if (!extensions) return "Closed";  // 2.1 without an extension schema: any status is allowed
  const std::vector<std::string>* statuses = extensions->find("TopicStatuses");
  if (statuses == nullptr) return {};
  for (const char* wanted : {"closed", "resolved", "solved", "done"})
    for (const std::string& s : *statuses)
      if (q(s).compare(QLatin1String(wanted), Qt::CaseInsensitive) == 0) return s;
  return {};
}

namespace {

struct UpdateContext {
  BcfArchive& archive;
  const ReviewOutcome& review;
  const ReviewReportOptions& report;
  const BcfUpdateOptions& options;
  bool v3 = false;
  std::string on;  ///< " on DATE, session NAME"

  XmlNode& markupOf(const std::string& guid) const {
    return archive.documents.at(guid + "/markup.bcf");
  }
  void comment(const std::string& guid, const std::string& text) const {
    addComment(markupOf(guid), v3, stableUuid(guid + "|comment|" + options.date + text),
               options.date, report.author, text);
  }
};

/// Plumb's earlier topic on the same unexpected object as `t`: the nearest whose reported
/// centre is within kSamePlaceM of `t`'s, of those not `taken` (already matched, or the GUID of
/// another finding of this review).
constexpr double kSamePlaceM = 0.5;
const BcfTopic* samePlace(const BcfArchive& archive, const BcfTopic& t,
                          const std::set<std::string>& taken) {
  const BcfTopic* nearest = nullptr;
  double best = kSamePlaceM;
  for (const BcfTopic& other : archive.topics) {
    if (!other.place || taken.count(other.guid) > 0 ||
        std::find(other.labels.begin(), other.labels.end(), "unexpected") == other.labels.end())
      continue;
    if (const double d = (*other.place - *t.place).norm(); d <= best) {
      best = d;
      nearest = &other;
    }
  }
  return nearest;
}

std::string stillThere(const UpdateContext& c, const BcfTopic& t) {
  if (t.place) {
    char centre[96];
    std::snprintf(centre, sizeof centre, ", centred at (%.2f, %.2f, %.2f)", t.place->x(),
                  t.place->y(), t.place->z());
    return "Plumb: still there" + c.on + ": " + t.title + centre;
  }
  if (const std::optional<std::size_t> e = elementIndex(c.review, t.ifcGuids))
    return "Plumb: still " + std::string(elementStatusName(c.review.elements[*e].status)) + c.on +
           ": " + figures(c.review.elements[*e]);
  return "Plumb: still " + t.title + c.on;
}

// This review's findings: a comment with the new figures on those the archive has (an
// unexpected object by its GUID, else by its place), a topic for each new one.
void commentOnFindings(const UpdateContext& c, BcfUpdateSummary& summary) {
  std::set<std::string> known, taken;
  for (const BcfTopic& t : c.archive.topics) known.insert(t.guid);
  std::vector<BcfTopic> findings = reviewBcfTopics(c.review, c.report);
  for (const BcfTopic& t : findings) taken.insert(t.guid);
  for (BcfTopic& t : findings) {
    if (known.count(t.guid) == 0 && t.place)
      if (const BcfTopic* same = samePlace(c.archive, t, taken)) {
        t.guid = same->guid;
        taken.insert(t.guid);
        ++summary.matchedByPlace;
      }
    if (known.count(t.guid) == 0) {
      addBcfTopic(c.archive, BcfProject{}, t, c.v3 ? BcfVersion::V3_0 : BcfVersion::V2_1,
                  c.report.bcf3Colouring);
      listInExtensions(c.archive, "TopicTypes", "TopicType", t.topicType);
      listInExtensions(c.archive, "TopicStatuses", "TopicStatus", t.topicStatus);
      ++summary.added;
      continue;
    }
    c.comment(t.guid, stillThere(c, t));
    ++summary.stillOut;
  }
}

// Plumb's earlier topics whose element this review finds within tolerance (verified, and
// closed when asked) or cannot judge (uncertain).
void verifyFixed(const UpdateContext& c,
                 const std::map<std::string, std::vector<std::size_t>>& plumbTopics,
                 BcfUpdateSummary& summary) {
  const std::string closed = c.options.closeVerified ? closedStatusOf(c.archive) : std::string();
  for (std::size_t e = 0; e < c.review.model.elements.size(); ++e) {
    const ElementReview& r = c.review.elements[e];
    const auto it = plumbTopics.find(c.review.model.elements[e].globalId);
    if (it == plumbTopics.end()) continue;
    for (const std::size_t index : it->second) {
      BcfTopic& t = c.archive.topics[index];
      if (r.status == ElementStatus::Uncertain)
        c.comment(t.guid, "Plumb: could not confirm" + c.on + ": uncertain, " + figures(r));
      if (r.status != ElementStatus::Within) continue;
      c.comment(t.guid, "Plumb: verified within tolerance" + c.on + ": " + figures(r));
      XmlNode* topic = c.markupOf(t.guid).child(QStringLiteral("Topic"));
      if (topic == nullptr) continue;
      addLabel(*topic, c.v3, "verified");
      listInExtensions(c.archive, "TopicLabels", "TopicLabel", "verified");
      ++summary.verified;
      if (closed.empty()) continue;
      topic->setAttribute(QStringLiteral("TopicStatus"), q(closed));
      t.topicStatus = closed;
      ++summary.closed;
    }
  }
  summary.closedStatus = closed;
  if (c.options.closeVerified && closed.empty() && summary.verified > 0)
    summary.note = "the project's extensions name no closed status; verified topics stay open";
}

}  // namespace

BcfUpdateSummary updateBcf(BcfArchive& archive, const ReviewOutcome& review,
                           const ReviewReportOptions& report, const BcfUpdateOptions& options) {
  const UpdateContext c{archive,
                        review,
                        report,
                        options,
                        archive.versionId.rfind("3.", 0) == 0,
                        " on " + options.date + ", session " + options.sessionName};
  // Only Plumb's own topics on elements (labelled Plumb, not unexpected) are verified: a
  // tracker's topic on an element may be about anything, and an unexpected object's selects
  // the element it stands by, which says nothing of the object.
  std::map<std::string, std::vector<std::size_t>> plumbTopics;
  const auto labelled = [](const BcfTopic& t, const char* label) {
    return std::find(t.labels.begin(), t.labels.end(), label) != t.labels.end();
  };
  for (std::size_t i = 0; i < archive.topics.size(); ++i) {
    const BcfTopic& t = archive.topics[i];
    if (!t.ifcGuids.empty() && labelled(t, "Plumb") && !labelled(t, "unexpected"))
      plumbTopics[t.ifcGuids.front()].push_back(i);
  }
  BcfUpdateSummary summary;
  commentOnFindings(c, summary);  // after the map: new topics are not verified in their review
  verifyFixed(c, plumbTopics, summary);
  return summary;
}

}  // namespace plumb
