#pragma once
// BIM Collaboration Format: writing review issues as BCF 2.1 (or 3.0) and reading any BCF 2.1
// or 3.0 archive back.
//
// A BCF file is a zip: `bcf.version`, `project.bcfp`, (3.0) `extensions.xml`, and one folder per
// topic GUID with `markup.bcf`, `viewpoint.bcfv` and `snapshot.png`. Elements are written in
// schema order; coordinates are the model's own frame, metres; angles in degrees.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "desktop/model/Model.h"
#include "report/XmlTree.h"

namespace plumb {

enum class BcfVersion { V2_1, V3_0 };

/// How a BCF 3.0 viewpoint marks its elements (2.1 viewpoints always select and colour them).
enum class Bcf3Colouring {
  /// Selected, not coloured: valid 3.0 that every reader Plumb is tested with reads (default).
  SelectionOnly,
  /// Also coloured, as the 3.0 schema writes it (Color > Components > Component). The readers
  /// many web tools are built on (@thatopen/components 3.4.8, @parametricos/bcf-js 0.2.6)
  /// expect 2.1's Color > Component there and fail on the whole archive.
  SchemaColour,
};

struct BcfCamera {
  Vec3d viewPoint = Vec3d::Zero();
  Vec3d direction = Vec3d::UnitX();
  Vec3d up = Vec3d::UnitZ();
  double fieldOfViewDeg = 55;  ///< Vertical; 45 to 60 for BCF 2.1 readers.
  double aspectRatio = 4.0 / 3.0;
};

/// A comment on a topic, as a tracker or a later review (BcfUpdate) wrote it.
struct BcfComment {
  std::string date, author, text;
};

struct BcfTopic {
  std::string guid;  ///< UUID, lowercase.
  std::string title, description, topicType, topicStatus;
  std::string author;        ///< An e-mail address.
  std::string creationDate;  ///< ISO 8601, UTC ("2026-12-16T15:00:00Z").
  std::vector<std::string> labels;
  std::vector<std::string> ifcGuids;  ///< Selected components (IFC GlobalIds, 22 characters).
  std::optional<BcfCamera> camera;
  std::string viewpointGuid;
  std::string snapshotPng;  ///< PNG bytes; empty for none.
  /// Of Plumb's unexpected objects: the centre it reported (BIM frame). Written in the
  /// description ("centred at (x, y, z)"), and read back from it for topics labelled Plumb.
  std::optional<Vec3d> place;
  // As read (writeBcf writes none of these):
  std::string modifiedDate, assignedTo;
  std::vector<BcfComment> comments;  ///< In the archive's order: the topic's history.
};

struct BcfProject {
  std::string projectId;  ///< UUID.
  std::string name;
  std::string modelFilename;  ///< Header/File/Filename of every topic, when set.
};

/// Writes `topics` as a BCF archive at `path` (temporary file, then rename). Throws Error.
void writeBcf(const std::string& path, const BcfProject& project,
              const std::vector<BcfTopic>& topics, BcfVersion version,
              Bcf3Colouring colouring = Bcf3Colouring::SelectionOnly);

/// A BCF archive as read: every XML document as a tree, every other file as bytes, and the
/// topics as Plumb understands them.
struct BcfArchive {
  std::string versionId;                     ///< "2.1", "3.0", ...
  std::vector<std::string> folders;          ///< Folder entries ("<guid>/").
  std::map<std::string, XmlNode> documents;  ///< .bcf, .bcfv, .bcfp, .version, .xml entries.
  std::map<std::string, std::string> files;  ///< Everything else (snapshots, schemas, models).
  std::vector<BcfTopic> topics;              ///< One per markup.bcf, in folder order.
};

/// Throws Error naming the file (and the entry) when it is not a readable BCF archive.
BcfArchive readBcf(const std::string& path);
/// The comments of a markup, in either version: 2.1's Markup > Comment, 3.0's Topic > Comments.
std::vector<const XmlNode*> bcfMarkupComments(const XmlNode& markup);
/// The folder of an archive entry ("<guid>/" of "<guid>/markup.bcf"); empty at the root.
std::string bcfFolderOf(const std::string& entry);
/// The topics of an archive's documents, one per markup.bcf, in folder order (readBcf's).
std::vector<BcfTopic> bcfTopicsOf(const BcfArchive& archive);
/// Adds `topic` to `archive` as its own folder (markup, viewpoint, snapshot) in `version`.
void addBcfTopic(BcfArchive& archive, const BcfProject& project, const BcfTopic& topic,
                 BcfVersion version, Bcf3Colouring colouring = Bcf3Colouring::SelectionOnly);
/// Writes an archive read with readBcf back out, every document re-serialized.
void writeBcfArchive(const std::string& path, const BcfArchive& archive);

/// What keeps the archive from Procore's BCF import (FIELD-FACTS.md): version 2.1, and per topic
/// Guid, Title, CreationDate, an e-mail CreationAuthor, a snapshot or viewpoint, and at least one
/// linked element. Empty when it qualifies.
std::vector<std::string> procoreProblems(const BcfArchive& archive);

/// A name-based (version 5) UUID: the same name always gets the same UUID.
std::string stableUuid(const std::string& name);
/// The current time, ISO 8601 UTC.
std::string isoUtcNow();

}  // namespace plumb
