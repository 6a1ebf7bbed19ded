#include "core/ErrorText.h"

#include <QCoreApplication>

namespace plumb {
namespace {

/// The sentence for each error code, marked for translation where it is written (lupdate reads
/// QT_TRANSLATE_NOOP; the text is translated when it is shown). %1 is the file, %2 the detail.
const char* sentenceFor(ErrorCode code) {
  switch (code) {
    case ErrorCode::FileNotFound:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cannot open '%1': %2.");
    case ErrorCode::FileUnreadable:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cannot read '%1': %2.");
    case ErrorCode::Truncated:
      return QT_TRANSLATE_NOOP("plumb::ErrorText",
                               "'%1' is incomplete: %2. Copy or download it again.");
    case ErrorCode::Corrupt:
      return QT_TRANSLATE_NOOP("plumb::ErrorText",
                               "'%1' is damaged: %2. Copy or download it again.");
    case ErrorCode::UnsupportedVersion:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "'%1' was written by a newer Plumb: %2.");
    case ErrorCode::UnsupportedFormat:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "'%1' is not a format Plumb reads: %2.");
    case ErrorCode::NotABuilding:
      return QT_TRANSLATE_NOOP("plumb::ErrorText",
                               "'%1' does not look like a building: %2. A pack needs rooms "
                               "enclosed by walls, floors and ceilings.");
    case ErrorCode::InvalidArgument:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Invalid setting: %2.");
    case ErrorCode::WriteFailed:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cannot write '%1': %2.");
    case ErrorCode::ExternalTool:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cannot process '%1': %2.");
    case ErrorCode::Cancelled:
      return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cancelled; nothing was written.");
  }
  return QT_TRANSLATE_NOOP("plumb::ErrorText", "Cannot process '%1': %2.");
}

QString translated(const char* text) {
  return QCoreApplication::translate("plumb::ErrorText", text);
}

}  // namespace

QString userMessage(const Error& error) {
  const QString file = QString::fromStdString(error.path());
  QString what = translated(sentenceFor(error.code()));
  // Replaced by hand, not with arg(): a detail may itself hold "%1".
  what.replace(
      QLatin1String("%1"),
      file.isEmpty() ? translated(QT_TRANSLATE_NOOP("plumb::ErrorText", "the input")) : file);
  what.replace(QLatin1String("%2"), QString::fromStdString(error.detail()));
  return what;
}

}  // namespace plumb
