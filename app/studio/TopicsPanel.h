#pragma once
// The Topics dock: the site's BCF topics (as a tracker and Plumb's reviews left them) with
// their status, element, room, assignee, latest date and history. A row flies to its element, as
// the element table does.

#include <QWidget>
#include <vector>

#include "report/SiteTopics.h"

class QLabel;
class QTableWidget;

namespace plumb::studio {

class TopicsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TopicsPanel(QWidget* parent = nullptr);
  /// Lists `topics`, read from `source` (shown above the table), with what an update that
  /// wrote them noted (in the tooltip above the table).
  void showTopics(const std::vector<SiteTopic>& topics, const QString& source,
                  const QStringList& notes = {});
  QTableWidget* table() const { return table_; }

 signals:
  void elementActivated(int element);

 private:
  QLabel* source_;
  QTableWidget* table_;
  std::vector<SiteTopic> topics_;
};

}  // namespace plumb::studio
