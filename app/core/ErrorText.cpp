#include "core/ErrorText.h"

#include <QCoreApplication>

namespace plumb {

QString userMessage(const Error& error) {
  const auto tr = [](const char* text) { return QCoreApplication::translate("plumb", text); };
  const QString file = QString::fromStdString(error.path());
  const QString detail = QString::fromStdString(error.detail());
  QString what;
  switch (error.code()) {
    case ErrorCode::FileNotFound:
      what = tr("Cannot open '%1': %2.");
      break;
    case ErrorCode::FileUnreadable:
      what = tr("Cannot read '%1': %2.");
      break;
    case ErrorCode::Truncated:
      what = tr("'%1' is incomplete: %2. Copy or download it again.");
      break;
    case ErrorCode::Corrupt:
      what = tr("'%1' is damaged: %2. Copy or download it again.");
      break;
    case ErrorCode::UnsupportedVersion:
      what = tr("'%1' was written by a newer Plumb: %2.");
      break;
    case ErrorCode::UnsupportedFormat:
      what = tr("'%1' is not a format Plumb reads: %2.");
      break;
    case ErrorCode::NotABuilding:
      what =
          tr("'%1' does not look like a building: %2. A pack needs rooms enclosed by walls, "
             "floors and ceilings.");
      break;
    case ErrorCode::InvalidArgument:
      what = tr("Invalid setting: %2.");
      break;
    case ErrorCode::WriteFailed:
      what = tr("Cannot write '%1': %2.");
      break;
    case ErrorCode::ExternalTool:
      what = tr("Cannot process '%1': %2.");
      break;
    case ErrorCode::Cancelled:
      what = tr("Cancelled; nothing was written.");
      break;
  }
  const QString shownFile = file.isEmpty() ? tr("the input") : file;
  what.replace(QLatin1String("%1"), shownFile);
  what.replace(QLatin1String("%2"), detail);
  return what;
}

}  // namespace plumb
