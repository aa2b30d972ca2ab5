// DebuggerWidget and InspectorWidget (Plugin-ZomeRationalize) fed traces recorded by
// zome::TraceRecorder from real growths: rows, counts, tree structure and signals.
#include <map>
#include <memory>

#include <QApplication>
#include <QListWidget>
#include <QPushButton>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include "DebuggerWidget.hh"
#include "InspectorWidget.hh"
#include "engine/analytic_surfaces.hpp"
#include "engine/repairing_growth.hpp"
#include "zome/grower.hpp"
#include "zome/trace.hpp"

using namespace zome;
using nlohmann::json;

namespace {

QApplication& app() {
  static int argc = 1;
  static char name[] = "widgets_test";
  static char* argv[] = {name, nullptr};
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static QApplication a(argc, argv);
  return a;
}

// A recorded growth on a plane disk (the default engine, `steps` steps).
std::vector<json> recordGrowth(long steps) {
  zome::test::PlaneDisk disk(4.0);
  GrowOptions o;
  o.b0World = 1.0;
  TraceRecorder trace;
  Grower g(disk, o, &trace);
  RunLimits limits;
  limits.maxSteps = steps;
  g.run(limits);
  return trace.records();
}

// A recorded growth that deadlocks and repairs.
std::vector<json> recordRepairingGrowth() {
  zome::test::RepairingGrowth growth;
  std::unique_ptr<TraceRecorder> trace;
  zome::test::growWithRepairs(growth, [&] {
    trace = std::make_unique<TraceRecorder>();
    return trace.get();
  });
  return trace->records();
}

int candidateRows(QTreeWidget* t) {
  int n = 0;
  for (QTreeWidgetItemIterator it(t); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() >= 0) ++n;
  return n;
}

TEST(DebuggerWidget, ShowsTheSearchTreeOfAFill) {
  app();
  const std::vector<json> records = recordGrowth(12);
  DebuggerWidget w;
  int shown = 0;
  for (const json& r : records) {
    if (r["type"] != "fill") continue;
    w.showFill(r);
    ++shown;
    EXPECT_EQ(w.segmentView()->topLevelItemCount(), (int)r["segment"]["nodes"].size());
    EXPECT_EQ(candidateRows(w.searchTree()), (int)r["candidates"].size());
    EXPECT_EQ(w.completedView()->topLevelItemCount(), (int)r["completed"].size());
    // Every candidate row hangs under its parent's row; groups are counted rows.
    for (const json& c : r["candidates"]) {
      QTreeWidgetItem* it = w.candidateItem(c["id"]);
      ASSERT_NE(it, nullptr);
      if (c["parent"].get<long>() < 0) {
        EXPECT_EQ(it->parent(), nullptr);
      } else {
        ASSERT_NE(it->parent(), nullptr);
        EXPECT_EQ(it->parent(), w.candidateItem(c["parent"]));
      }
      EXPECT_EQ(it->text(5).toStdString(), c["reason"].get<std::string>());
    }
    int groupRows = 0;
    long groupCount = 0;
    for (QTreeWidgetItemIterator it(w.searchTree()); *it; ++it)
      if ((*it)->data(0, Qt::UserRole).toInt() < 0) {
        ++groupRows;
        groupCount += (*it)->text(0).section(QChar(0xD7), 1).toLong();  // "… ×N"
      }
    long expectedRows = (long)r["filtered"].size(), expectedCount = 0;
    for (const json& f : r["filtered"]) expectedCount += f["count"].get<long>();
    for (auto c = r["cuts"].begin(); c != r["cuts"].end(); ++c)
      if (c.value().get<long>() > 0) {
        ++expectedRows;
        expectedCount += c.value().get<long>();
      }
    EXPECT_EQ(groupRows, expectedRows);
    EXPECT_EQ(groupCount, expectedCount) << "filtered and cut candidates are counted, not dropped";
  }
  EXPECT_GT(shown, 5);
}

TEST(DebuggerWidget, SelectingACandidateEmitsItsRecord) {
  app();
  const std::vector<json> records = recordGrowth(4);
  const json* fill = nullptr;
  for (const json& r : records)
    if (r["type"] == "fill" && !r["winner"]["candidates"].empty()) fill = &r;
  ASSERT_NE(fill, nullptr);
  DebuggerWidget w;
  w.showFill(*fill);
  QString got;
  QObject::connect(&w, &DebuggerWidget::candidateSelected, [&](const QString& s) { got = s; });
  const long id = (*fill)["winner"]["candidates"].back();
  QTreeWidgetItem* it = w.candidateItem(id);
  ASSERT_NE(it, nullptr);
  EXPECT_TRUE(it->font(0).bold()) << "the winner's candidates are shown in bold";
  w.searchTree()->setCurrentItem(it);
  ASSERT_FALSE(got.isEmpty());
  const json c = json::parse(got.toStdString());
  EXPECT_EQ(c["id"].get<long>(), id);
  EXPECT_EQ(c["reason"], "accepted");
}

TEST(DebuggerWidget, HistorySelectsAndRewinds) {
  app();
  const std::vector<json> records = recordGrowth(6);
  DebuggerWidget w;
  int fills = 0;
  for (const json& r : records)
    if (r["type"] == "fill") {
      w.addToHistory(r);
      ++fills;
    }
  ASSERT_EQ(w.historyList()->count(), fills);
  long selected = -1, rewound = -1;
  QObject::connect(&w, &DebuggerWidget::fillSelected, [&](long k) { selected = k; });
  QObject::connect(&w, &DebuggerWidget::rewindRequested, [&](long k) { rewound = k; });
  EXPECT_FALSE(w.rewindButton()->isEnabled());
  w.historyList()->setCurrentRow(3);
  EXPECT_EQ(selected, 3);
  ASSERT_TRUE(w.rewindButton()->isEnabled());
  w.rewindButton()->click();
  EXPECT_EQ(rewound, 3);
  w.clearHistory();
  EXPECT_EQ(w.historyList()->count(), 0);
}

TEST(InspectorWidget, ListsRepairsRefusalsAndHoles) {
  app();
  const std::vector<json> records = recordRepairingGrowth();
  int repairs = 0, refused = 0, holes = 0;
  for (const json& r : records) {
    if (r["type"] == "repair") ++repairs;
    if (r["type"] == "fill") {
      if (r.contains("refused")) ++refused;
      for (const json& f : r["finished"])
        if (f["interior"].get<bool>()) ++holes;
    }
  }
  ASSERT_GT(repairs, 0) << "the narrow growth is meant to deadlock";
  InspectorWidget w;
  w.setRecords(records);
  EXPECT_EQ(w.repairsGroup()->childCount(), repairs);
  EXPECT_EQ(w.refusedGroup()->childCount(), refused);
  EXPECT_EQ(w.holesGroup()->childCount(), holes);
  QString got;
  QObject::connect(&w, &InspectorWidget::repairSelected, [&](const QString& s) { got = s; });
  w.view()->setCurrentItem(w.repairsGroup()->child(0));
  ASSERT_FALSE(got.isEmpty());
  const json first = json::parse(got.toStdString());
  json expected;
  for (const json& r : records)
    if (r["type"] == "repair") {
      expected = r;
      break;
    }
  EXPECT_EQ(first, expected) << "the signal carries the trace's own record";
  EXPECT_EQ(w.repairsGroup()->child(0)->text(4).toInt(), (int)expected["removed"].size());
  if (holes > 0) {
    QString hole;
    QObject::connect(&w, &InspectorWidget::holeSelected, [&](const QString& s) { hole = s; });
    w.view()->setCurrentItem(w.holesGroup()->child(0));
    EXPECT_TRUE(json::parse(hole.toStdString())["interior"].get<bool>());
  }
  w.clear();
  EXPECT_EQ(w.repairsGroup()->childCount(), 0);
}

}  // namespace
