#include "studio/TaskRunner.h"

#include <QLabel>
#include <QProgressBar>

#include "studio/BackgroundTask.h"
#include "studio/Dialogs.h"

namespace plumb::studio {

TaskRunner::TaskRunner(QWidget* window, Dialogs* dialogs, QLabel* status, QProgressBar* progress)
    : QObject(window), window_(window), dialogs_(dialogs), status_(status), progress_(progress) {}

void TaskRunner::run(const QString& what, std::function<void(const Progress&)> work,
                     std::function<void()> done) {
  if (task_) {
    dialogs_->error(window_, tr("Busy"),
                    tr("Wait for %1 to finish, or cancel it (Esc).").arg(taskName_));
    return;
  }
  taskName_ = what;
  task_ = new BackgroundTask(std::move(work), this);
  status_->setText(what + QStringLiteral("..."));
  progress_->setValue(0);
  progress_->show();
  emit started();
  connect(task_, &BackgroundTask::progressed, this, [this](const QString& stage, double fraction) {
    status_->setText(taskName_ + QStringLiteral(": ") + stage);
    progress_->setValue(int(fraction * 1000));
    emit progressed(stage, fraction);
  });
  connect(task_, &BackgroundTask::finished, this,
          [this, what, done = std::move(done)](const QString& error, bool cancelled) {
            end(what, error, cancelled, done);
          });
  task_->start();
}

void TaskRunner::end(const QString& what, const QString& error, bool cancelled,
                     const std::function<void()>& done) {
  task_->deleteLater();
  task_ = nullptr;
  progress_->hide();
  emit stopped();
  if (cancelled) {
    status_->setText(tr("%1: cancelled, nothing was written.").arg(what));
  } else if (!error.isEmpty()) {
    status_->setText(tr("%1 failed.").arg(what));
    dialogs_->error(window_, tr("%1 failed").arg(what), error);
  } else {
    status_->setText(tr("%1: done.").arg(what));
    done();
  }
  emit finished(what, cancelled ? tr("cancelled") : error);
}

void TaskRunner::cancel() {
  if (task_) task_->cancel();
}

}  // namespace plumb::studio
