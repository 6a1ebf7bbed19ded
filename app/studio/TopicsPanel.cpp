#include "studio/TopicsPanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace plumb::studio {
namespace {

QString q(const std::string& text) {
  return QString::fromStdString(text);
}

// The history as a tooltip: one comment a paragraph, oldest first.
QString historyText(const SiteTopic& t) {
  QStringList lines;
  for (const BcfComment& c : t.history)
    lines << QStringLiteral("%1, %2: %3").arg(q(c.date), q(c.author), q(c.text));
  return lines.join(QStringLiteral("\n\n"));
}

}  // namespace

TopicsPanel::TopicsPanel(QWidget* parent)
    : QWidget(parent),
      source_(new QLabel(tr("Open a BCF archive of the site (File > Open Topics)."), this)),
      table_(new QTableWidget(0, 7, this)) {
  source_->setWordWrap(true);
  table_->setHorizontalHeaderLabels({tr("Status"), tr("Title"), tr("Element"), tr("Room"),
                                     tr("Assigned to"), tr("Date"), tr("Comments")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setSortingEnabled(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(source_);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    const QTableWidgetItem* item = table_->item(row, 0);
    if (item == nullptr) return;
    const std::size_t index = item->data(Qt::UserRole).toULongLong();
    if (index < topics_.size() && topics_[index].element)
      emit elementActivated(int(*topics_[index].element));
  });
}

void TopicsPanel::showTopics(const std::vector<SiteTopic>& topics, const QString& source,
                             const QStringList& notes) {
  topics_ = topics;
  table_->setSortingEnabled(false);
  table_->setRowCount(int(topics.size()));
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const SiteTopic& t = topics[i];
    const QString history = historyText(t);
    const QStringList cells = {q(t.status),
                               q(t.title),
                               q(t.elementName),
                               q(t.room),
                               q(t.assignedTo),
                               q(t.date),
                               QString::number(t.history.size())};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setData(Qt::UserRole, qulonglong(i));
      if (!history.isEmpty()) item->setToolTip(history);
      table_->setItem(int(i), c, item);
    }
  }
  table_->setSortingEnabled(true);
  table_->resizeColumnsToContents();
  source_->setText(notes.isEmpty() ? tr("Topics in %1: %2").arg(source).arg(topics.size())
                                   : tr("Topics in %1: %2 (%3 notes on the update; hover "
                                        "for them)")
                                         .arg(source)
                                         .arg(topics.size())
                                         .arg(notes.size()));
  source_->setToolTip(notes.join(QLatin1Char('\n')));
}

}  // namespace plumb::studio
