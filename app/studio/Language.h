#pragma once
// Plumb Studio's language: the setting (Tools > Language, or --language) and the translators
// for it (Plumb's own, built in with lrelease, and Qt's). A chosen language applies to the
// windows made after it is installed: Plumb Studio installs the setting's at start.

#include <QString>
#include <QTranslator>
#include <memory>

namespace plumb::studio {

/// "en", "es" or "de", from the setting (default "en").
QString languageSetting();
void setLanguageSetting(const QString& code);

class Language {
 public:
  Language();
  ~Language();
  /// Replaces the translators installed by this object with those of `code`; false when
  /// Plumb has no translation for it (English is then used).
  bool install(const QString& code);

 private:
  std::unique_ptr<QTranslator> ours_, qt_;
};

}  // namespace plumb::studio
