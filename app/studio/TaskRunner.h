#pragma once
// Plumb Studio's long work, one task at a time: each runs on a worker thread (BackgroundTask)
// with its stage and progress in the status bar, can be cancelled, and tells what came of it.
// A second task while one runs is refused with a dialog naming the first.

#include <QObject>
#include <QString>
#include <functional>

#include "headset/common/Progress.h"

class QLabel;
class QProgressBar;
class QWidget;

namespace plumb::studio {

class BackgroundTask;
class Dialogs;

class TaskRunner : public QObject {
  Q_OBJECT
 public:
  /// `status` and `progress` are the status bar's; `window` is the dialogs' parent.
  TaskRunner(QWidget* window, Dialogs* dialogs, QLabel* status, QProgressBar* progress);

  bool busy() const { return task_ != nullptr; }
  /// Runs `work` (which may throw plumb::Error) on a worker thread; `done` runs on the GUI
  /// thread once it succeeded. A failure is shown in a dialog; a cancelled task writes nothing.
  void run(const QString& what, std::function<void(const Progress&)> work,
           std::function<void()> done);
  /// Asks the running task to stop; it finishes as cancelled.
  void cancel();

 signals:
  void started();
  void progressed(const QString& stage, double fraction);
  /// The work ended, before `done` runs.
  void stopped();
  /// After `done`: `error` is empty on success, "cancelled" when the user stopped it.
  void finished(const QString& what, const QString& error);

 private:
  void end(const QString& what, const QString& error, bool cancelled,
           const std::function<void()>& done);

  QWidget* window_;
  Dialogs* dialogs_;
  QLabel* status_;
  QProgressBar* progress_;
  BackgroundTask* task_ = nullptr;
  QString taskName_;
};

}  // namespace plumb::studio
