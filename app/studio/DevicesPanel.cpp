#include "studio/DevicesPanel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace plumb::studio {

DevicesPanel::DevicesPanel(QWidget* parent)
    : QWidget(parent),
      devices_(new QComboBox(this)),
      state_(new QLabel(tr("No headset yet: add one."), this)),
      sessions_(new QTreeWidget(this)),
      add_(new QPushButton(tr("Add..."), this)),
      refresh_(new QPushButton(tr("Connect"), this)),
      push_(new QPushButton(tr("Push pack"), this)),
      pull_(new QPushButton(tr("Pull..."), this)),
      delete_(new QPushButton(tr("Delete"), this)) {
  state_->setWordWrap(true);
  state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  sessions_->setHeaderLabels(
      {tr("Session"), tr("Room"), tr("Registration"), tr("Fitness"), tr("Size (MB)"), tr("State")});
  sessions_->setRootIsDecorated(false);
  sessions_->header()->setStretchLastSection(true);
  add_->setToolTip(tr("Add a headset by its Device Portal address"));
  refresh_->setToolTip(tr("Connect and list the sessions recorded on the headset"));
  push_->setToolTip(tr("Send the current pack and wait until the headset activates it"));
  pull_->setToolTip(tr("Copy the selected session here, verified file by file"));
  delete_->setToolTip(tr("Delete the selected session from the headset"));
  auto* row = new QHBoxLayout;
  row->addWidget(devices_, 1);
  row->addWidget(add_);
  auto* buttons = new QGridLayout;
  buttons->addWidget(refresh_, 0, 0);
  buttons->addWidget(push_, 0, 1);
  buttons->addWidget(pull_, 1, 0);
  buttons->addWidget(delete_, 1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(state_);
  layout->addLayout(buttons);
  layout->addWidget(sessions_, 1);
  connect(add_, &QPushButton::clicked, this, &DevicesPanel::addRequested);
  connect(refresh_, &QPushButton::clicked, this, &DevicesPanel::refreshRequested);
  connect(push_, &QPushButton::clicked, this, &DevicesPanel::pushRequested);
  connect(pull_, &QPushButton::clicked, this, [this] {
    if (!selectedSession().isEmpty()) emit pullRequested(selectedSession());
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (!selectedSession().isEmpty()) emit deleteRequested(selectedSession());
  });
  setBusy(false, false);
}

void DevicesPanel::setDevices(const QVector<device::DeviceProfile>& devices,
                              const QString& current) {
  devices_->clear();
  for (const device::DeviceProfile& d : devices) devices_->addItem(d.name, d.url);
  const int at = devices_->findText(current);
  if (at >= 0) devices_->setCurrentIndex(at);
}

QString DevicesPanel::currentDevice() const {
  return devices_->currentText();
}

void DevicesPanel::setState(const QString& text) {
  state_->setText(text);
}

void DevicesPanel::setSessions(const QVector<device::SessionEntry>& sessions) {
  sessions_->clear();
  for (const device::SessionEntry& s : sessions) {
    auto* item = new QTreeWidgetItem(sessions_);
    item->setText(0, s.name);
    item->setText(1, s.room);
    item->setText(2, s.registration);
    item->setText(3, s.registration.isEmpty() ? QString() : QString::number(s.fitness, 'f', 3));
    item->setText(4, QString::number(double(s.bytes) / 1e6, 'f', 1));
    item->setText(5, s.complete ? tr("finished") : tr("recording"));
    item->setToolTip(0, s.started.isEmpty() ? s.name : tr("Started %1").arg(s.started));
  }
  for (int c = 0; c < sessions_->columnCount(); ++c) sessions_->resizeColumnToContents(c);
  if (sessions_->topLevelItemCount() > 0) sessions_->setCurrentItem(sessions_->topLevelItem(0));
}

QString DevicesPanel::selectedSession() const {
  const QTreeWidgetItem* item = sessions_->currentItem();
  return item ? item->text(0) : QString();
}

void DevicesPanel::setBusy(bool busy, bool havePack) {
  const bool device = devices_->count() > 0;
  add_->setEnabled(!busy);
  refresh_->setEnabled(!busy && device);
  push_->setEnabled(!busy && device && havePack);
  pull_->setEnabled(!busy && device);
  delete_->setEnabled(!busy && device);
}

}  // namespace plumb::studio
