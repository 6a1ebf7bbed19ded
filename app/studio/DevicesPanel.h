#pragma once
// The Devices dock: the saved headsets, the connection state, and the sessions on the chosen
// one (push the pack, pull or delete a session). The main window runs the transfers.

#include <QVector>
#include <QWidget>

#include "device/DeviceLink.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTreeWidget;

namespace plumb::studio {

class DevicesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DevicesPanel(QWidget* parent = nullptr);
  void setDevices(const QVector<device::DeviceProfile>& devices, const QString& current);
  QString currentDevice() const;
  void setState(const QString& text);
  void setSessions(const QVector<device::SessionEntry>& sessions);
  QString selectedSession() const;
  void setBusy(bool busy, bool havePack);
  QTreeWidget* sessions() const { return sessions_; }
  QPushButton* pushButton() const { return push_; }

 signals:
  void addRequested();
  void refreshRequested();
  void pushRequested();
  void pullRequested(const QString& session);
  void deleteRequested(const QString& session);

 private:
  QComboBox* devices_;
  QLabel* state_;
  QTreeWidget* sessions_;
  QPushButton *add_, *refresh_, *push_, *pull_, *delete_;
};

}  // namespace plumb::studio
