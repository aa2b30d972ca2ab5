#include "DebuggerWidget.hh"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

using nlohmann::json;

namespace {

constexpr int kIndexRole = Qt::UserRole;  // candidate row: index into the fill's "candidates"; group rows: -1

QString number(const json& v, int precision = 4) {
  if (v.is_number()) return QString::number(v.get<double>(), 'g', precision);
  return QStringLiteral("–");
}

QString text(const json& v) { return QString::fromStdString(v.is_string() ? v.get<std::string>() : v.dump()); }

QString collisionText(const json& c) {
  if (!c.is_object()) return QString();
  QString s = text(c["kind"]);
  QStringList ids;
  for (const json& id : c["ids"]) ids << (id.get<long>() < 0 ? QStringLiteral("new") : QString::number(id.get<long>()));
  s += " " + ids.join("–");
  if (c.value("candidate", -1L) >= 0) s += QString(" (candidate %1)").arg(c["candidate"].get<long>());
  return s;
}

QString cutLabel(const std::string& reason) {
  if (reason == "cost") return QStringLiteral("cut by the cost bound");
  if (reason == "branching") return QStringLiteral("cut by the branching limit");
  if (reason == "budget") return QStringLiteral("cut by the search budget");
  return QString::fromStdString("cut: " + reason);
}

}  // namespace

DebuggerWidget::DebuggerWidget(QWidget* parent) : QWidget(parent) {
  summary_ = new QLabel(tr("No segment yet"), this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  segment_ = new QTreeWidget(this);
  segment_->setRootIsDecorated(false);
  segment_->setHeaderLabels({tr("node"), tr("id"), tr("angle"), tr("G"), tr("position")});

  tree_ = new QTreeWidget(this);
  tree_->setObjectName("debuggerSearchTree");  // names for scripts' and tests' findChild
  tree_->setHeaderLabels({tr("candidate"), tr("depth"), tr("placement"), tr("cost"), tr("fill cost"), tr("reason"),
                          tr("collided with")});
  tree_->setUniformRowHeights(true);  // thousands of rows

  completed_ = new QTreeWidget(this);
  completed_->setRootIsDecorated(false);
  completed_->setHeaderLabels(
      {tr("fill"), tr("candidates"), tr("raw cost"), tr("min angle"), tr("max angle"), tr("penalty"), tr("cost"), tr("new best")});

  history_ = new QListWidget(this);
  history_->setObjectName("debuggerHistory");
  rewind_ = new QPushButton(tr("Rewind to here"), this);
  rewind_->setEnabled(false);

  auto* historyBox = new QWidget(this);
  auto* hl = new QVBoxLayout(historyBox);
  hl->setContentsMargins(0, 0, 0, 0);
  hl->addWidget(new QLabel(tr("Committed fills"), historyBox));
  hl->addWidget(history_);
  hl->addWidget(rewind_);

  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(segment_);
  split->addWidget(tree_);
  split->addWidget(completed_);
  split->addWidget(historyBox);
  split->setStretchFactor(1, 3);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(split);

  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &DebuggerWidget::onTreeSelection);
  // Each level indents its rows: the id column grows with the rows shown, so no id is elided.
  connect(tree_, &QTreeWidget::itemExpanded, this, [this] { tree_->resizeColumnToContents(0); });
  connect(history_, &QListWidget::itemSelectionChanged, this, &DebuggerWidget::onHistorySelection);
  connect(rewind_, &QPushButton::clicked, this, [this] {
    if (QListWidgetItem* it = history_->currentItem()) emit rewindRequested(it->data(kIndexRole).toLongLong());
  });
}

void DebuggerWidget::showFill(const json& fill) {
  segment_->clear();
  tree_->clear();
  completed_->clear();
  candidates_ = json::array();
  if (!fill.is_object() || fill.value("type", "") != "fill") {
    summary_->setText(tr("No segment yet"));
    return;
  }
  const json& seg = fill["segment"];
  const json& ids = seg.contains("ids") ? seg["ids"] : json::array();
  for (size_t i = 0; i < seg["nodes"].size(); ++i) {
    auto* it = new QTreeWidgetItem(segment_);
    it->setText(0, i == 0 || i + 1 == seg["nodes"].size() ? QString("u%1 (end)").arg(i) : QString("u%1").arg(i));
    it->setText(1, i < ids.size() ? text(ids[i]) : QString());
    it->setText(2, number(seg["angles"][i], 5) + "°");
    it->setText(3, number(seg["g"][i], 5));
    it->setText(4, text(seg["nodes"][i]));
  }

  // The search tree: candidates under their parent; filtered groups under theirs; cut groups on top.
  candidates_ = fill["candidates"];
  std::map<long, QTreeWidgetItem*> items;
  std::vector<long> winner;
  for (const json& id : fill["winner"]["candidates"]) winner.push_back(id.get<long>());
  QList<QTreeWidgetItem*> roots;
  for (size_t i = 0; i < candidates_.size(); ++i) {
    const json& c = candidates_[i];
    const long id = c["id"], parent = c["parent"];
    auto* it = new QTreeWidgetItem;
    it->setText(0, QString::number(id));
    it->setText(1, QString::number(c["depth"].get<int>()));
    it->setText(2, QString("%1/%2").arg(c.value("strut", -1)).arg(c["placement"].get<int>()));
    it->setText(3, number(c["cost"]));
    it->setText(4, number(c["fillCost"]));
    it->setText(5, text(c["reason"]));
    it->setText(6, collisionText(c["collidedWith"]));
    it->setData(0, kIndexRole, (int)i);
    if (std::find(winner.begin(), winner.end(), id) != winner.end()) {
      QFont f = it->font(0);
      f.setBold(true);
      for (int col = 0; col < 7; ++col) it->setFont(col, f);
    }
    items[id] = it;
    auto p = items.find(parent);
    if (parent >= 0 && p != items.end()) p->second->addChild(it);
    else roots << it;
  }
  long filtered = 0;
  for (const json& g : fill.value("filtered", json::array())) {
    auto* it = new QTreeWidgetItem;
    const long count = g["count"];
    filtered += count;
    it->setText(0, tr("filtered ×%1").arg(count));
    it->setText(1, QString::number(g["depth"].get<int>()));
    it->setText(2, QString("%1/–").arg(g["strut"].get<int>()));
    it->setText(5, text(g["reason"]));
    it->setData(0, kIndexRole, -1);
    auto p = items.find(g["parent"].get<long>());
    if (p != items.end()) p->second->addChild(it);
    else roots << it;
  }
  long cut = 0;
  for (auto c = fill["cuts"].begin(); c != fill["cuts"].end(); ++c) {
    const long count = c.value();
    if (count <= 0) continue;
    cut += count;
    auto* it = new QTreeWidgetItem;
    it->setText(0, tr("%1 ×%2").arg(cutLabel(c.key())).arg(count));
    it->setText(5, QString::fromStdString(c.key()));
    it->setData(0, kIndexRole, -1);
    roots << it;
  }
  tree_->addTopLevelItems(roots);
  tree_->resizeColumnToContents(0);

  int n = 0;
  for (const json& c : fill.value("completed", json::array())) {
    auto* it = new QTreeWidgetItem(completed_);
    QStringList path;
    for (const json& id : c["candidates"]) path << QString::number(id.get<long>());
    it->setText(0, QString::number(n++));
    it->setText(1, path.join(" → "));
    it->setText(2, number(c["rawCost"]));
    it->setText(3, number(c["minAngle"], 5) + "°");
    it->setText(4, number(c["maxAngle"], 5) + "°");
    it->setText(5, number(c["penalty"]));
    it->setText(6, number(c["cost"]));
    it->setText(7, c["newBest"].get<bool>() ? tr("yes") : tr("no"));
  }

  const json& win = fill["winner"];
  QString best = fill.value("found", false)
                     ? tr("best fill: %1 panels, cost %2 (raw %3)")
                           .arg(win["panels"].size())
                           .arg(number(win.value("cost", json())))
                           .arg(number(win.value("rawCost", json())))
                     : tr("no valid fill");
  summary_->setText(tr("Fill %1 (%2): %3 segment, rule %4; %5 candidates listed, %6 filtered, %7 cut; %8 complete "
                       "fills; %9")
                        .arg(fill["index"].get<long>())
                        .arg(text(fill.value("outcome", json("open"))))
                        .arg(text(seg.value("kind", json("?"))))
                        .arg(text(seg["rule"]))
                        .arg(candidates_.size())
                        .arg(filtered)
                        .arg(cut)
                        .arg(n)
                        .arg(best));
}

QTreeWidgetItem* DebuggerWidget::candidateItem(long id) const {
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    const int i = (*it)->data(0, kIndexRole).toInt();
    if (i >= 0 && i < (int)candidates_.size() && candidates_[i]["id"].get<long>() == id) return *it;
  }
  return nullptr;
}

bool DebuggerWidget::selectFill(long k) {
  for (int row = 0; row < history_->count(); ++row)
    if (history_->item(row)->data(kIndexRole).toLongLong() == k) {
      history_->setCurrentRow(row);
      history_->scrollToItem(history_->item(row));
      return true;
    }
  return false;
}

bool DebuggerWidget::selectCandidate(long id) {
  QTreeWidgetItem* it = candidateItem(id);
  if (!it) return false;
  for (QTreeWidgetItem* p = it->parent(); p; p = p->parent()) p->setExpanded(true);
  tree_->clearSelection();  // selecting the selected row again still shows it
  tree_->setCurrentItem(it);
  tree_->scrollToItem(it);
  return true;
}

void DebuggerWidget::addToHistory(const json& fill) {
  if (!fill.is_object() || fill.value("type", "") != "fill") return;
  const long k = fill["index"];
  const json& win = fill["winner"];
  auto* it = new QListWidgetItem(tr("fill %1: %2, %3 panels%4")
                                     .arg(k)
                                     .arg(text(fill.value("outcome", json("open"))))
                                     .arg(win["panels"].size())
                                     .arg(fill.value("found", false) ? ", cost " + number(win.value("cost", json()))
                                                                     : QString()),
                                 history_);
  it->setData(kIndexRole, (qlonglong)k);
}

void DebuggerWidget::clearHistory() {
  history_->clear();
  rewind_->setEnabled(false);
}

void DebuggerWidget::onTreeSelection() {
  const QList<QTreeWidgetItem*> sel = tree_->selectedItems();
  if (sel.isEmpty()) return;
  const int i = sel.front()->data(0, kIndexRole).toInt();
  if (i < 0 || i >= (int)candidates_.size()) return;  // a group row
  emit candidateSelected(QString::fromStdString(candidates_[i].dump()));
}

void DebuggerWidget::onHistorySelection() {
  QListWidgetItem* it = history_->currentItem();
  rewind_->setEnabled(it != nullptr);
  if (it) emit fillSelected(it->data(kIndexRole).toLongLong());
}
