#pragma once
// A Plumb Studio project (.plumbsite, JSON): the model (path and SHA-256), the preparation
// parameters, the pack and the edits of its workspaces, the device profiles' names (never
// passwords), the sessions reviewed and the site's topics (a BCF archive). Saved atomically; read
// with errors that name the file and the problem.

#include <QString>
#include <QStringList>

#include "core/WorkspaceEdits.h"
#include "headset/pack/Pack.h"

namespace plumb {

struct SiteProject {
  QString modelPath;
  QString modelSha256;
  QString packPath;
  PackParameters parameters;
  WorkspaceEdits edits;  ///< Of the pack's workspaces, replayed on opening.
  QStringList devices;
  QStringList sessions;  ///< Folders reviewed, oldest first.
  QString topicsPath;    ///< The BCF archive the Topics dock lists; empty for none.
};

/// Paths are stored relative to the project file's folder when they lie under it.
void saveSiteProject(const SiteProject& project, const QString& path);
/// Throws Error(FileNotFound / FileUnreadable / UnsupportedVersion / InvalidArgument) naming
/// the file.
SiteProject loadSiteProject(const QString& path);

}  // namespace plumb
