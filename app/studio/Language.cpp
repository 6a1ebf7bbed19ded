#include "studio/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>

namespace plumb::studio {

QString languageSetting() {
  return QSettings().value(QStringLiteral("language"), QStringLiteral("en")).toString();
}

void setLanguageSetting(const QString& code) {
  QSettings().setValue(QStringLiteral("language"), code);
}

Language::Language() = default;

Language::~Language() {
  install(QStringLiteral("en"));
}

bool Language::install(const QString& code) {
  for (auto* translator : {&ours_, &qt_}) {
    if (*translator) QCoreApplication::removeTranslator(translator->get());
    translator->reset();
  }
  if (code == QLatin1String("en")) return true;
  ours_ = std::make_unique<QTranslator>();
  if (!ours_->load(QStringLiteral(":/translations/plumb_") + code)) {
    ours_.reset();
    return false;
  }
  QCoreApplication::installTranslator(ours_.get());
  qt_ = std::make_unique<QTranslator>();
  if (qt_->load(QStringLiteral("qtbase_") + code,
                QLibraryInfo::location(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt_.get());
  else
    qt_.reset();
  return true;
}

}  // namespace plumb::studio
