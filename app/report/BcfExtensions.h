#pragma once
// The values a BCF project's extensions allow (topic types, statuses, priorities, labels, users,
// snippet types, stages), read from either form and written in either:
// - BCF 3.0: `extensions.xml`, one list per kind (Extensions > TopicTypes > TopicType, ...);
// - BCF 2.1: the extension schema project.bcfp names (usually `extensions.xsd`), which redefines
//   markup.xsd's simple types with enumerations (TopicType, TopicStatus, ..., UserIdType).

#include <optional>
#include <string>
#include <vector>

#include "report/Bcf.h"

namespace plumb {

/// One kind of value: its 3.0 list and item names, and its 2.1 simple type.
struct BcfExtensionKind {
  const char* list;  ///< "TopicTypes"
  const char* item;  ///< "TopicType"
  const char* type;  ///< "TopicType" (2.1's simple type)
};
/// The seven kinds, in the 3.0 schema's order.
const std::vector<BcfExtensionKind>& bcfExtensionKinds();

/// The allowed values of each kind, by its 3.0 list name, in bcfExtensionKinds' order; a kind
/// with no values is absent.
struct BcfExtensionLists {
  std::vector<std::pair<std::string, std::vector<std::string>>> lists;

  const std::vector<std::string>* find(const std::string& list) const;
  /// Adds `value` to `list` (made when absent, in schema order) unless it is there or empty.
  void add(const std::string& list, const std::string& value);
  /// Every value of `other` added.
  void addAll(const BcfExtensionLists& other);
};

/// The archive's extensions; none when it has no extensions document (a 2.1 archive without an
/// extension schema allows any value).
std::optional<BcfExtensionLists> bcfExtensionsOf(const BcfArchive& archive);

/// Replaces the archive's extensions with `lists`, in `version`'s form: 3.0's extensions.xml,
/// or 2.1's extensions.xsd (named in project.bcfp's ExtensionSchema).
void setBcfExtensions(BcfArchive& archive, const BcfExtensionLists& lists, BcfVersion version);

/// The values the archive's topics use, by list (types, statuses, priorities, labels, stages,
/// snippet types; and the users they name when `withUsers`).
BcfExtensionLists bcfValuesUsed(const BcfArchive& archive, bool withUsers);

}  // namespace plumb
