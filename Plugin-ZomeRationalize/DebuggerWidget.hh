#pragma once
/// @file DebuggerWidget.hh
/// The step-through debugger of Plugin-ZomeRationalize: shows one "fill" record of the search
/// trace (zome/trace.hpp, the same JSON `zome rationalize --trace` writes): the segment (nodes,
/// front angles, G, the §3.2 rule), the candidate search as a tree (parent → child, with depth,
/// cost, fill cost, prune reason and what a candidate collided with; filtered and cut candidates
/// as counted group rows), the winner and the completed-fill figures; and the history of
/// committed fills. It only displays records: no engine calls, no geometry.
#include <QWidget>

#include <nlohmann/json.hpp>

class QLabel;
class QListWidget;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

class DebuggerWidget : public QWidget {
  Q_OBJECT
public:
  explicit DebuggerWidget(QWidget* parent = nullptr);

  /// Shows fill record `fill` (type "fill"); anything else clears the view.
  void showFill(const nlohmann::json& fill);
  /// Appends a fill record to the history (one row per record, selectable).
  void addToHistory(const nlohmann::json& fill);
  void clearHistory();

  // For tests and the plugin: the parts of the view.
  QTreeWidget* segmentView() const { return segment_; }
  QTreeWidget* searchTree() const { return tree_; }
  QTreeWidget* completedView() const { return completed_; }
  QListWidget* historyList() const { return history_; }
  QPushButton* rewindButton() const { return rewind_; }
  QLabel* summaryLabel() const { return summary_; }
  /// The tree row of candidate `id` in the current fill (nullptr if none).
  QTreeWidgetItem* candidateItem(long id) const;
  /// Selects the history row of fill k as a click would (fillSelected follows); false if none.
  bool selectFill(long k);
  /// Selects the tree row of candidate `id` of the shown fill as a click would (its parents
  /// expanded, candidateSelected follows); false if none.
  bool selectCandidate(long id);

signals:
  /// A candidate row was selected: its JSON (as in the trace), for the ghost panel and the
  /// collided-with element.
  void candidateSelected(const QString& candidateJson);
  /// A history row was selected: the fill's index k.
  void fillSelected(long k);
  /// "Rewind to here": replay the deterministic growth up to fill k.
  void rewindRequested(long k);

private:
  void onTreeSelection();
  void onHistorySelection();

  QLabel* summary_;
  QTreeWidget* segment_;
  QTreeWidget* tree_;
  QTreeWidget* completed_;
  QListWidget* history_;
  QPushButton* rewind_;
  nlohmann::json candidates_ = nlohmann::json::array();  // of the shown fill, by row data index
};
