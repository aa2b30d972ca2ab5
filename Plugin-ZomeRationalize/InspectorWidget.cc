#include "InspectorWidget.hh"

#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

using nlohmann::json;

namespace {

constexpr int kEntryRole = Qt::UserRole;  // index into entries_ (group rows: -1)
constexpr int kKindRole = Qt::UserRole + 1;

QString where(const json& p) {
  if (!p.is_array() || p.size() != 3) return QStringLiteral("?");
  return QString("(%1, %2, %3)")
      .arg(p[0].get<double>(), 0, 'g', 4)
      .arg(p[1].get<double>(), 0, 'g', 4)
      .arg(p[2].get<double>(), 0, 'g', 4);
}

QString refilledText(const json& r) {
  const json& v = r.value("refilled", json());
  if (v.is_boolean()) return v.get<bool>() ? QObject::tr("yes") : QObject::tr("no");
  return QObject::tr("not yet known");
}

}  // namespace

InspectorWidget::InspectorWidget(QWidget* parent) : QWidget(parent) {
  summary_ = new QLabel(this);
  tree_ = new QTreeWidget(this);
  tree_->setHeaderLabels({tr("what"), tr("step"), tr("level"), tr("radius"), tr("removed"), tr("re-opened"),
                          tr("refilled"), tr("reason"), tr("where")});
  repairs_ = new QTreeWidgetItem(tree_);
  refused_ = new QTreeWidgetItem(tree_);
  holes_ = new QTreeWidgetItem(tree_);
  for (QTreeWidgetItem* g : {repairs_, refused_, holes_}) {
    g->setData(0, kEntryRole, -1);
    g->setExpanded(true);
  }
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(tree_);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &InspectorWidget::onSelection);
  updateTitles();
}

void InspectorWidget::clear() {
  for (QTreeWidgetItem* g : {repairs_, refused_, holes_}) qDeleteAll(g->takeChildren());
  entries_.clear();
  updateTitles();
}

void InspectorWidget::setRecords(const std::vector<json>& records) {
  clear();
  for (const json& r : records) addRows(r);
  updateTitles();  // once: it sizes the first column over every row
}

void InspectorWidget::addRecord(const json& r) {
  addRows(r);
  updateTitles();
}

void InspectorWidget::addRows(const json& r) {
  if (!r.is_object()) return;
  const std::string type = r.value("type", "");
  auto add = [&](QTreeWidgetItem* group, const char* kind, json entry) -> QTreeWidgetItem* {
    auto* it = new QTreeWidgetItem(group);
    it->setData(0, kEntryRole, (int)entries_.size());
    it->setData(0, kKindRole, kind);
    entries_.push_back(std::move(entry));
    return it;
  };
  if (type == "repair") {
    QTreeWidgetItem* it = add(repairs_, "repair", r);
    it->setText(0, tr("repair %1").arg(r.value("repair", 0)));
    it->setText(1, QString::number(r.value("index", -1L)));
    it->setText(2, QString::number(r["level"].get<int>()));
    it->setText(3, QString::number(r.value("radius", 0.0), 'g', 4));
    it->setText(4, QString::number(r["removed"].size()));
    it->setText(5, QString::number(r["reopened"].size()));
    it->setText(6, refilledText(r));
    it->setText(7, QString::fromStdString(r.value("kind", std::string())));  // the deadlock's kind
    it->setText(8, where(r.value("where", json())));
  } else if (type == "fill") {
    const long k = r["index"];
    if (r.contains("refused")) {
      json e = r["refused"];
      e["index"] = k;
      e["segment"] = r["segment"];
      QTreeWidgetItem* it = add(refused_, "refused", e);
      it->setText(0, tr("refused repair"));
      it->setText(1, QString::number(k));
      it->setText(2, QString::number(e.value("level", 0)));
      it->setText(7, QString::fromStdString(e.value("reason", "")));
      it->setText(8, where(e.value("where", json())));
    }
    for (const json& f : r.value("finished", json::array())) {
      if (!f.value("interior", false)) continue;
      json e = f;
      e["index"] = k;
      QTreeWidgetItem* it = add(holes_, "hole", e);
      it->setText(0, tr("hole at node %1").arg(f.value("node", -1)));
      it->setText(1, QString::number(k));
      const bool boundary = f.value("boundary", true);
      it->setText(7, boundary ? tr("stopped by the boundary rule %1 inside the rim")
                                    .arg(f.value("rimDistance", json()).is_number()
                                             ? QString::number(f["rimDistance"].get<double>(), 'g', 3)
                                             : QStringLiteral("?"))
                              : tr("given up (no fill, no repair)"));
      it->setText(8, where(f.value("where", json())));
    }
  }
}

void InspectorWidget::updateTitles() {
  repairs_->setText(0, tr("Repairs (%1)").arg(repairs_->childCount()));
  refused_->setText(0, tr("Refused repairs (%1)").arg(refused_->childCount()));
  holes_->setText(0, tr("Holes: interior finishes (%1)").arg(holes_->childCount()));
  summary_->setText(tr("repairs: %1, refused: %2, holes: %3")
                        .arg(repairs_->childCount())
                        .arg(refused_->childCount())
                        .arg(holes_->childCount()));
  tree_->resizeColumnToContents(0);  // the group titles and "refused at step …" in full
}

void InspectorWidget::onSelection() {
  const QList<QTreeWidgetItem*> sel = tree_->selectedItems();
  if (sel.isEmpty()) return;
  const int i = sel.front()->data(0, kEntryRole).toInt();
  if (i < 0 || i >= (int)entries_.size()) return;
  const QString kind = sel.front()->data(0, kKindRole).toString();
  const QString text = QString::fromStdString(entries_[i].dump());
  if (kind == "repair") emit repairSelected(text);
  else if (kind == "refused") emit refusedSelected(text);
  else emit holeSelected(text);
}
