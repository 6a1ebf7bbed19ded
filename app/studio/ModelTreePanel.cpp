#include "studio/ModelTreePanel.h"

#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTreeView>
#include <QVBoxLayout>

namespace plumb::studio {
namespace {

constexpr int kElementRole = Qt::UserRole + 1;

QString text(const std::string& s, const QString& fallback) {
  return s.empty() ? fallback : QString::fromStdString(s);
}

}  // namespace

ModelTreePanel::ModelTreePanel(QWidget* parent)
    : QWidget(parent),
      search_(new QLineEdit(this)),
      tree_(new QTreeView(this)),
      items_(new QStandardItemModel(this)),
      filter_(new QSortFilterProxyModel(this)) {
  search_->setPlaceholderText(tr("Search elements (name, type, GlobalId)"));
  search_->setClearButtonEnabled(true);
  filter_->setSourceModel(items_);
  filter_->setRecursiveFilteringEnabled(true);
  filter_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  filter_->setFilterKeyColumn(-1);
  tree_->setModel(filter_);
  tree_->setHeaderHidden(false);
  tree_->setUniformRowHeights(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(search_);
  layout->addWidget(tree_);
  connect(search_, &QLineEdit::textChanged, filter_, &QSortFilterProxyModel::setFilterFixedString);
  connect(items_, &QStandardItemModel::itemChanged, this, [this](QStandardItem*) {
    if (!updating_) emitVisibility();
  });
  connect(tree_->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& current) {
            const QVariant e = current.siblingAtColumn(0).data(kElementRole);
            if (e.isValid()) emit elementSelected(e.toInt());
          });
}

void ModelTreePanel::showModel(const Model& model) {
  updating_ = true;
  elementCount_ = model.elements.size();
  items_->clear();
  itemOfElement_.clear();
  items_->setHorizontalHeaderLabels({tr("Element"), tr("GlobalId")});
  std::map<QString, QStandardItem*> storeys;
  std::map<std::pair<QString, QString>, QStandardItem*> types;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const ModelElement& element = model.elements[e];
    const QString storey = text(element.storey, tr("(no storey)"));
    const QString type = text(element.type, tr("(no type)"));
    const auto checkable = [](QStandardItem* item) {
      item->setCheckable(true);
      item->setCheckState(Qt::Checked);
      return item;
    };
    QStandardItem*& s = storeys[storey];
    if (!s) {
      s = checkable(new QStandardItem(storey));
      items_->appendRow({s, new QStandardItem});
    }
    QStandardItem*& t = types[{storey, type}];
    if (!t) {
      t = checkable(new QStandardItem(type));
      s->appendRow({t, new QStandardItem});
    }
    auto* item = checkable(new QStandardItem(text(element.name, tr("(unnamed)"))));
    item->setData(int(e), kElementRole);
    t->appendRow({item, new QStandardItem(QString::fromStdString(element.globalId))});
    itemOfElement_[int(e)] = item;
  }
  tree_->expandToDepth(0);
  tree_->resizeColumnToContents(0);
  updating_ = false;
}

void ModelTreePanel::setShown(const QString& storeyOrType, bool shown) {
  const QList<QStandardItem*> found =
      items_->findItems(storeyOrType, Qt::MatchExactly | Qt::MatchRecursive, 0);
  for (QStandardItem* item : found) item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
}

void ModelTreePanel::emitVisibility() {
  std::vector<bool> shown(elementCount_, true);
  for (const auto& [element, item] : itemOfElement_) {
    bool on = item->checkState() == Qt::Checked;
    for (const QStandardItem* p = item->parent(); p && on; p = p->parent())
      on = p->checkState() == Qt::Checked;
    shown[std::size_t(element)] = on;
  }
  emit visibilityChanged(shown);
}

void ModelTreePanel::selectElement(int element) {
  const auto it = itemOfElement_.find(element);
  if (it == itemOfElement_.end()) return;
  const QModelIndex index = filter_->mapFromSource(it->second->index());
  if (!index.isValid()) return;
  tree_->setCurrentIndex(index);
  tree_->scrollTo(index);
}

int ModelTreePanel::selectedElement() const {
  const QVariant e = tree_->currentIndex().siblingAtColumn(0).data(kElementRole);
  return e.isValid() ? e.toInt() : -1;
}

}  // namespace plumb::studio
