#pragma once
// The Model dock of Plumb Studio's main window: the model's elements by storey and type.

#include <QWidget>
#include <map>
#include <vector>

#include "desktop/model/Model.h"

class QLineEdit;
class QSortFilterProxyModel;
class QStandardItem;
class QStandardItemModel;
class QTreeView;

namespace plumb::studio {

/// Storey, then type, then element, with a search field.
class ModelTreePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ModelTreePanel(QWidget* parent = nullptr);
  void showModel(const Model& model);
  void selectElement(int element);
  int selectedElement() const;
  QLineEdit* searchField() const { return search_; }
  QTreeView* tree() const { return tree_; }
  /// Shows or hides a storey, a type within it, or an element, as its check box does.
  void setShown(const QString& storeyOrType, bool shown);

 signals:
  void elementSelected(int element);
  /// Per element: whether it is shown (its box and its type's and storey's are checked).
  void visibilityChanged(const std::vector<bool>& shown);

 private:
  void emitVisibility();
  bool updating_ = false;
  std::size_t elementCount_ = 0;
  QLineEdit* search_;
  QTreeView* tree_;
  QStandardItemModel* items_;
  QSortFilterProxyModel* filter_;
  std::map<int, QStandardItem*> itemOfElement_;
};

}  // namespace plumb::studio
