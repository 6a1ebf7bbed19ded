#include "report/SiteTopics.h"

#include <unordered_map>

namespace plumb {
namespace {

// The workspace whose bounds hold the element's centre (BIM frame), the smallest if several.
std::string roomOf(const Pack& pack, const Vec3d& centreBim) {
  const Vec3f p = (centreBim - pack.origin).cast<float>();
  const PackWorkspace* best = nullptr;
  float bestVolume = 0;
  for (const PackWorkspace& w : pack.workspaces) {
    if (!w.holds(p)) continue;
    const float volume = (w.boundsMax - w.boundsMin).prod();
    if (best == nullptr || volume < bestVolume) {
      best = &w;
      bestVolume = volume;
    }
  }
  return best ? best->name : std::string();
}

}  // namespace

std::vector<SiteTopic> siteTopics(const BcfArchive& archive, const Model& model, const Pack* pack) {
  std::unordered_map<std::string, std::uint32_t> byGlobalId;
  for (std::uint32_t e = 0; e < model.elements.size(); ++e)
    byGlobalId.emplace(model.elements[e].globalId, e);
  const std::vector<Eigen::AlignedBox3f> bounds = elementBounds(model);
  std::vector<SiteTopic> rows;
  rows.reserve(archive.topics.size());
  for (const BcfTopic& t : archive.topics) {
    SiteTopic row;
    row.guid = t.guid;
    row.status = t.topicStatus;
    row.title = t.title;
    row.date = t.modifiedDate.empty() ? t.creationDate : t.modifiedDate;
    if (!t.comments.empty() && t.comments.back().date > row.date) row.date = t.comments.back().date;
    row.history = t.comments;
    row.assignedTo = t.assignedTo;
    if (!t.ifcGuids.empty()) {
      row.elementName = t.ifcGuids.front();
      if (const auto it = byGlobalId.find(t.ifcGuids.front()); it != byGlobalId.end()) {
        row.element = it->second;
        row.elementName = model.elements[it->second].name;
        if (pack != nullptr && it->second < bounds.size() && !bounds[it->second].isEmpty())
          row.room = roomOf(*pack, bounds[it->second].center().cast<double>() + model.origin);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace plumb
