// plumb-studio: Plumb's desktop application (Qt Widgets + VTK).

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>
#include <QTimer>

#include "studio/Language.h"
#include "studio/MainWindow.h"
#include "studio/SceneView.h"

int main(int argc, char** argv) {
  // --help and --version answer without a display.
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "--help" || a == "-h" || a == "--version" || a == "-v")
      qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  plumb::studio::SceneView::useVtkSurfaceFormat();
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("Plumb"));
  QCoreApplication::setApplicationName(QStringLiteral("Plumb Studio"));
  QCoreApplication::setApplicationVersion(QStringLiteral(PLUMB_VERSION_STRING));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Plumb Studio: prepare sites, review sessions."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo(QStringLiteral("demo"),
                                QStringLiteral("Open the sample site that 'plumb demo' wrote (in "
                                               "the folder given, else plumb-demo), ready to "
                                               "review."));
  const QCommandLineOption language(QStringLiteral("language"),
                                    QStringLiteral("en, es or de (default: the setting)."),
                                    QStringLiteral("CODE"));
  parser.addOptions({demo, language});
  parser.addPositionalArgument(QStringLiteral("MODEL|DIR"),
                               QStringLiteral("A model to open (with --demo: the demo folder)."));
  parser.process(app);

  plumb::studio::Language translation;
  translation.install(parser.isSet(language) ? parser.value(language)
                                             : plumb::studio::languageSetting());

  plumb::studio::MainWindow window(plumb::studio::systemDialogs());
  window.show();
  const QStringList models = parser.positionalArguments();
  if (parser.isSet(demo)) {
    const QString folder = models.isEmpty() ? QStringLiteral("plumb-demo") : models.first();
    QTimer::singleShot(0, &window, [&window, folder] { window.openDemo(folder); });
  } else if (!models.isEmpty())
    QTimer::singleShot(0, &window, [&window, models] { window.openModel(models.first()); });
  return app.exec();
}
