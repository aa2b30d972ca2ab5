// Plugin machinery: Plugin-ZomeExport loads through QPluginLoader, exposes OpenFlipper's
// interfaces and the batch marker, offers the export table as save filters, and its toolbox
// shows the parts list and follows a change of the real size.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QPluginLoader>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "studio/BasePlugin/BaseInterface.hh"
#include "studio/BasePlugin/FileInterface.hh"
#include "studio/BasePlugin/LoggingInterface.hh"
#include "studio/BasePlugin/ScriptInterface.hh"
#include "studio/BasePlugin/ToolboxInterface.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/io/exporters.hpp"
#include "zome/io/model_json.hpp"

namespace {

QObject* exportPlugin() {
  static QPluginLoader loader(ZOME_STUDIO_PLUGINS "/libPlugin-ZomeExport.so");
  QObject* plugin = loader.instance();
  EXPECT_NE(plugin, nullptr) << loader.errorString().toStdString();
  return plugin;
}

bool hasMethod(QObject* o, const char* signature) {
  return o->metaObject()->indexOfMethod(QMetaObject::normalizedSignature(signature).constData()) >= 0;
}

// The row of the toolbox table whose first cell starts with `part`, as "part|code|count|length".
QString row(QTableWidget* table, const QString& part) {
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 0)->text().startsWith(part)) {
      QStringList cells;
      for (int c = 0; c < table->columnCount(); ++c) cells << table->item(r, c)->text();
      return cells.join('|');
    }
  return QString();
}

}  // namespace

TEST(Plugins, ExportPluginHasOpenFlipperInterfaces) {
  QObject* plugin = exportPlugin();
  ASSERT_NE(plugin, nullptr);
  auto* base = qobject_cast<BaseInterface*>(plugin);
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->name(), "ZomeExport");
  EXPECT_EQ(base->name().remove(' ').toLower(), "zomeexport");
  EXPECT_NE(qobject_cast<FileInterface*>(plugin), nullptr);
  EXPECT_NE(qobject_cast<ToolboxInterface*>(plugin), nullptr);
  EXPECT_NE(qobject_cast<LoggingInterface*>(plugin), nullptr);
  EXPECT_NE(qobject_cast<ScriptInterface*>(plugin), nullptr);
  EXPECT_TRUE(hasMethod(plugin, "noguiSupported()"));  // loaded in batch mode
  for (const char* slot : {"saveVZome(int,QString)", "saveBom(int,QString)", "save(int,QString)", "partsList(int)",
                           "saveObject(int,QString)", "partsScale(int,QString,QString)", "saveFormat(int,QString,QString)"})
    EXPECT_TRUE(hasMethod(plugin, slot)) << slot;
}

TEST(Plugins, SaveFiltersComeFromTheExportTable) {
  auto* file = qobject_cast<FileInterface*>(exportPlugin());
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(file->supportedType(), DATA_ZOME_MODEL);
  const QStringList filters = file->getSaveFilters().split(";;");
  // Every table format has a filter (struts as solids by their .struts.obj).
  EXPECT_EQ(filters.size(), int(zome::io::exportFormats().size()));
  EXPECT_TRUE(filters.contains("Balls and struts OBJ (*.struts.obj)"));
  EXPECT_TRUE(filters.contains("vZome (*.vzome)"));
  EXPECT_TRUE(filters.contains("Parts list CSV (*.csv)"));
  EXPECT_TRUE(filters.contains("Parts list JSON (*.json)"));
  for (const QString& f : filters) {
    const QString pattern = f.mid(f.indexOf("(*") + 2).section(' ', 0, 0).remove(')');
    const zome::io::ExportFormat* format = zome::io::exportFormatForPath(("x" + pattern).toStdString());
    ASSERT_NE(format, nullptr) << f.toStdString();
    EXPECT_TRUE(f.startsWith(QString::fromStdString(format->filterName))) << "the filter saves its own format: " << f.toStdString();
  }
}

TEST(Plugins, ToolboxShowsThePartsListAtTheChosenSize) {
  QObject* plugin = exportPlugin();
  ASSERT_NE(plugin, nullptr);
  studio::ObjectStore store;
  PluginFunctions::setObjectStore(&store);
  auto object = std::make_unique<studio::ZomeModelObject>();
  object->model = zome::io::readModel(ZOME_TEST_DATA "/export/grid3x2.zome.json");
  object->name = "grid";
  const int id = store.add(std::move(object));

  QWidget* toolbox = nullptr;
  QSignalSpy spy(plugin, SIGNAL(addToolbox(QString, QWidget*)));
  ASSERT_TRUE(QMetaObject::invokeMethod(plugin, "pluginsInitialized", Qt::DirectConnection));
  ASSERT_EQ(spy.count(), 1);
  toolbox = qvariant_cast<QWidget*>(spy.at(0).at(1));
  ASSERT_NE(toolbox, nullptr);
  auto* table = toolbox->findChild<QTableWidget*>();
  auto* size = toolbox->findChild<QLineEdit*>();
  QComboBox* mode = nullptr;
  for (QComboBox* c : toolbox->findChildren<QComboBox*>())
    if (c->count() == 3) mode = c;
  ASSERT_TRUE(table && size && mode);

  // Zometool's own parts: 12 balls, B0 struts 46.3 mm.
  EXPECT_EQ(row(table, "ball"), "ball|PZB-BAL-W|12|");
  EXPECT_EQ(row(table, "B0"), "B0 blue short|PST-B0-BLU|17|46.3");
  EXPECT_FALSE(row(table, "Q").isEmpty());  // the squares' panel class
  // 1.39 m wide: the 3 B0 along the width become 463.3 mm each.
  mode->setCurrentIndex(2);
  size->setText("1.39m");
  EXPECT_EQ(row(table, "B0"), "B0 blue short|PST-B0-BLU|17|463.3");
  size->setText("13.9cm");
  EXPECT_EQ(row(table, "B0"), "B0 blue short|PST-B0-BLU|17|46.3");
  size->setText("nonsense");  // a bad length empties the table instead of showing stale numbers
  EXPECT_EQ(table->rowCount(), 0);
  size->setText("1m");
  // A model that changes is shown again; a deleted one disappears.
  QMetaObject::invokeMethod(plugin, "slotObjectUpdated", Qt::DirectConnection, Q_ARG(int, id));
  EXPECT_GT(table->rowCount(), 0);
  store.remove(id);
  QMetaObject::invokeMethod(plugin, "slotAllCleared", Qt::DirectConnection);
  EXPECT_EQ(table->rowCount(), 0);
  delete toolbox;
  PluginFunctions::setObjectStore(nullptr);
}

// A model that changes while the toolbox is hidden (another toolbox page, or batch mode) is
// listed again only when the toolbox is shown; while shown, at most twice a second (the parts
// list runs the validator, and a growing model changes 20 times a second).
TEST(Plugins, ToolboxRefreshesAChangingModelOnlyWhenShown) {
  QObject* plugin = exportPlugin();
  ASSERT_NE(plugin, nullptr);
  studio::ObjectStore store;
  PluginFunctions::setObjectStore(&store);
  auto object = std::make_unique<studio::ZomeModelObject>();
  object->model = zome::io::readModel(ZOME_TEST_DATA "/export/grid3x2.zome.json");
  studio::ZomeModelObject* model = object.get();
  const int id = store.add(std::move(object));
  QSignalSpy spy(plugin, SIGNAL(addToolbox(QString, QWidget*)));
  ASSERT_TRUE(QMetaObject::invokeMethod(plugin, "pluginsInitialized", Qt::DirectConnection));
  ASSERT_EQ(spy.count(), 1);
  QWidget* toolbox = qvariant_cast<QWidget*>(spy.at(0).at(1));
  auto* table = toolbox->findChild<QTableWidget*>();
  ASSERT_TRUE(table);
  ASSERT_EQ(row(table, "ball"), "ball|PZB-BAL-W|12|");

  const zome::ZomeModel example = zome::io::readModel(ZOME_TEST_DATA "/models/example.zome.json");
  const QString exampleBalls = QString("ball|PZB-BAL-W|%1|").arg(example.nodes.size());
  ASSERT_NE(exampleBalls, row(table, "ball"));
  model->model = example;
  QMetaObject::invokeMethod(plugin, "slotObjectUpdated", Qt::DirectConnection, Q_ARG(int, id));
  EXPECT_EQ(row(table, "ball"), "ball|PZB-BAL-W|12|") << "hidden: not recomputed";
  toolbox->show();
  QCoreApplication::processEvents();
  EXPECT_EQ(row(table, "ball"), exampleBalls) << "shown: the current parts";

  model->model = zome::io::readModel(ZOME_TEST_DATA "/export/grid3x2.zome.json");
  QMetaObject::invokeMethod(plugin, "slotObjectUpdated", Qt::DirectConnection, Q_ARG(int, id));
  EXPECT_EQ(row(table, "ball"), exampleBalls) << "shown: coalesced, not at once";
  QTest::qWait(700);
  EXPECT_EQ(row(table, "ball"), "ball|PZB-BAL-W|12|") << "within half a second";
  delete toolbox;
  PluginFunctions::setObjectStore(nullptr);
}
