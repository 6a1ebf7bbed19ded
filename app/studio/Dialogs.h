#pragma once
// Every file and message dialog Plumb Studio shows goes through this interface, so that GUI
// tests can answer them in advance (as KeePassXC's tests do) instead of driving modal windows.

#include <QString>
#include <memory>

class QWidget;

namespace plumb::studio {

class Dialogs {
 public:
  virtual ~Dialogs() = default;
  virtual QString openFileName(QWidget* parent, const QString& title, const QString& filter) = 0;
  virtual QString saveFileName(QWidget* parent, const QString& title, const QString& filter) = 0;
  virtual QString existingFolder(QWidget* parent, const QString& title) = 0;
  /// What happened and what to do about it.
  virtual void error(QWidget* parent, const QString& title, const QString& text) = 0;
};

/// The real dialogs (QFileDialog, QMessageBox).
std::unique_ptr<Dialogs> systemDialogs();

}  // namespace plumb::studio
