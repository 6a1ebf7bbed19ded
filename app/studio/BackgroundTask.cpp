// TBB before Qt: Qt's `emit` keyword collides with a name in TBB's headers.
#include <tbb/task_arena.h>

#include "studio/BackgroundTask.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>
#include <QThread>
#include <thread>

#include "core/ErrorText.h"
#include "device/DeviceError.h"

namespace plumb::studio {

BackgroundTask::BackgroundTask(std::function<void(const Progress&)> work, QObject* parent)
    : QObject(parent),
      work_(std::move(work)),
      cancel_(std::make_shared<std::atomic<bool>>(false)) {}

BackgroundTask::~BackgroundTask() {
  cancel_->store(true);
}

void BackgroundTask::start() {
  running_ = true;
  QPointer<BackgroundTask> self(this);
  auto cancel = cancel_;
  auto work = work_;
  // A QThread (not a bare std::thread): Qt's timers, which the Device Portal client's stall
  // timeout and cancel polling use, only run in threads Qt started.
  QThread* thread = QThread::create([self, cancel, work] {
    QElapsedTimer sinceReport;
    sinceReport.start();
    Progress progress;
    progress.cancel = cancel.get();
    progress.report = [&](const std::string& stage, double fraction) {
      if (sinceReport.elapsed() < 50 && fraction < 1.0) return;
      sinceReport.restart();
      const QString text = QString::fromStdString(stage);
      QMetaObject::invokeMethod(
          qApp,
          [self, text, fraction] {
            if (self) emit self->progressed(text, fraction);
          },
          Qt::QueuedConnection);
    };
    QString error;
    bool cancelled = false;
    try {
      // One core stays free for the GUI thread: the event loop keeps its pace even on a
      // two-core laptop.
      tbb::task_arena arena(std::max(1, int(std::thread::hardware_concurrency()) - 1));
      arena.execute([&] { work(progress); });
    } catch (const Error& e) {
      cancelled = e.code() == ErrorCode::Cancelled;
      error = userMessage(e);
    } catch (const device::DeviceError& e) {
      cancelled = e.kind() == device::DeviceError::Kind::Cancelled;
      error = e.message();
    } catch (const std::exception& e) {
      error = QString::fromLocal8Bit(e.what());
    }
    if (cancel->load()) cancelled = true;
    QMetaObject::invokeMethod(
        qApp,
        [self, error, cancelled] {
          if (!self) return;
          self->running_ = false;
          emit self->finished(cancelled ? QString() : error, cancelled);
        },
        Qt::QueuedConnection);
  });
  QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  thread->start();
}

void BackgroundTask::cancel() {
  cancel_->store(true);
}

}  // namespace plumb::studio
