#pragma once
// The BCF topics of a site as Studio's Topics dock lists them: each topic's status, title, the
// element it selects (found in the model by GlobalId), the room it is in (the pack workspace
// around the element), whom it is assigned to, its latest date and its history (the comments,
// oldest first).

#include <optional>
#include <string>
#include <vector>

#include "desktop/model/Model.h"
#include "headset/pack/Pack.h"
#include "report/Bcf.h"

namespace plumb {

struct SiteTopic {
  std::string guid, status, title;
  std::optional<std::uint32_t> element;  ///< Index into the model's elements; none when absent.
  std::string elementName;               ///< Or the GlobalId, when the model lacks it.
  std::string room;                      ///< The workspace's name; empty when none holds it.
  std::string date;                      ///< Modified, else created (ISO 8601).
  std::string assignedTo;                ///< Whom the tracker assigned it to; empty when none.
  std::vector<BcfComment> history;
};

/// One row per topic of `archive`, in its order. `pack` may be null (no rooms then).
std::vector<SiteTopic> siteTopics(const BcfArchive& archive, const Model& model, const Pack* pack);

}  // namespace plumb
