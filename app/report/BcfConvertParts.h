#pragma once
// The parts of a BCF conversion (report/BcfConvert.h), one document kind each. Internal to it.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "report/Bcf.h"

namespace plumb {

struct BcfConvertContext {
  const BcfArchive& in;
  BcfArchive& out;
  BcfVersion to;
  Bcf3Colouring colouring;
  std::vector<std::string>& notes;
  std::set<std::string> droppedViewpoints;  ///< .bcfv documents not carried (no camera for 3.0).
  XmlNode documentList{QStringLiteral("Documents")};  ///< 3.0's documents.xml entries made.

  bool toV3() const { return to == BcfVersion::V3_0; }
  /// Adds `text` to the notes unless it is there.
  void note(const std::string& text);
};

/// The viewpoints a markup lists, in either version (2.1 Markup > Viewpoints, 3.0 Topic >
/// Viewpoints > ViewPoint).
std::vector<const XmlNode*> markupViewpoints(const XmlNode& markup);

/// The markup of topic folder `folder` ("<guid>/") in the target version.
XmlNode convertedMarkup(const XmlNode& markup, const std::string& folder, BcfConvertContext& c);

/// A viewpoint in the target version; none when 3.0 needs a camera it lacks. `aspectRatio` is
/// 3.0's AspectRatio where the source has none.
std::optional<XmlNode> convertedViewpoint(const XmlNode& visualization, double aspectRatio,
                                          BcfConvertContext& c);

}  // namespace plumb
