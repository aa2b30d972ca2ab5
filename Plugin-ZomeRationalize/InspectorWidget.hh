#pragma once
/// @file InspectorWidget.hh
/// The deadlock inspector of Plugin-ZomeRationalize: every repair (where, level, radius, panels
/// removed, nodes re-opened, whether the refill succeeded), every refused repair and every
/// interior finish (a hole left in the model) with its reason and location, read from the
/// search trace's records (zome/trace.hpp) — the same JSON `zome rationalize --trace` writes.
/// It only displays records: no engine calls, no geometry.
#include <vector>

#include <QWidget>

#include <nlohmann/json.hpp>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

class InspectorWidget : public QWidget {
  Q_OBJECT
public:
  explicit InspectorWidget(QWidget* parent = nullptr);

  /// Replaces the lists by what `records` (trace records in file order) contain.
  void setRecords(const std::vector<nlohmann::json>& records);
  /// Adds what one record contains (a "repair" record, or a "fill" record's refusal and holes).
  void addRecord(const nlohmann::json& record);
  void clear();

  QTreeWidget* view() const { return tree_; }
  QTreeWidgetItem* repairsGroup() const { return repairs_; }
  QTreeWidgetItem* refusedGroup() const { return refused_; }
  QTreeWidgetItem* holesGroup() const { return holes_; }

signals:
  /// A repair row was selected: the "repair" record (JSON text), to ghost its removed panels.
  void repairSelected(const QString& repairJson);
  /// A refused repair was selected: {"index", "reason", "level", "where", "segment"}.
  void refusedSelected(const QString& refusalJson);
  /// A hole was selected: the finish entry of the fill record plus its "index".
  void holeSelected(const QString& finishJson);

private:
  void onSelection();
  void addRows(const nlohmann::json& record);  // addRecord without the titles and the column width
  void updateTitles();

  QLabel* summary_;
  QTreeWidget* tree_;
  QTreeWidgetItem *repairs_, *refused_, *holes_;
  std::vector<nlohmann::json> entries_;  // by row data index
};
