#pragma once
// Long work off the GUI thread: the engine and app functions the CLI calls, run on a worker
// thread with a Progress whose reports reach the GUI thread (at most every 50 ms) and whose
// cancel flag the GUI sets. The GUI thread is never blocked.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "headset/common/Progress.h"

namespace plumb::studio {

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  /// `work` runs on a worker thread; it may throw plumb::Error (its message is shown).
  explicit BackgroundTask(std::function<void(const Progress&)> work, QObject* parent = nullptr);
  ~BackgroundTask() override;

  void start();
  void cancel();
  bool running() const { return running_; }

 signals:
  void progressed(const QString& stage, double fraction);
  /// `error` is empty on success; `cancelled` when the user stopped it.
  void finished(const QString& error, bool cancelled);

 private:
  std::function<void(const Progress&)> work_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool running_ = false;
};

}  // namespace plumb::studio
