#include "studio/Dialogs.h"

#include <QFileDialog>
#include <QMessageBox>

namespace plumb::studio {
namespace {

class SystemDialogs : public Dialogs {
 public:
  QString openFileName(QWidget* parent, const QString& title, const QString& filter) override {
    return QFileDialog::getOpenFileName(parent, title, QString(), filter);
  }
  QString saveFileName(QWidget* parent, const QString& title, const QString& filter) override {
    return QFileDialog::getSaveFileName(parent, title, QString(), filter);
  }
  QString existingFolder(QWidget* parent, const QString& title) override {
    return QFileDialog::getExistingDirectory(parent, title);
  }
  void error(QWidget* parent, const QString& title, const QString& text) override {
    QMessageBox::critical(parent, title, text);
  }
};

}  // namespace

std::unique_ptr<Dialogs> systemDialogs() {
  return std::make_unique<SystemDialogs>();
}

}  // namespace plumb::studio
