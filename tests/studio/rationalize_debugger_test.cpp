// Plugin-ZomeRationalize inside the plugin (offscreen, no host). Its Debugger and Inspector tabs:
// a traced start + step fills the debugger's history from the TraceRecorder; selecting a fill
// highlights its winner panels, selecting a candidate ghosts its corners on the model object;
// "Rewind to here" replays the growth into a new model. With ZOME_WRITE_DOCS_IMAGES=1 the
// Debugger tab is also written to docs/images/rationalize_debugger.png (the Inspector's picture,
// with real repairs, comes from docs/examples/screenshot_inspector.ofs). And a faces correction
// whose later growth cannot grow, against rationalize().
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include <QCoreApplication>
#include <QListWidget>
#include <QPluginLoader>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTreeWidget>

#include <nlohmann/json.hpp>

#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/faces_correction.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"
#include "zome/rationalize.hpp"
#include "strip_mesh.hpp"

namespace {

QObject* rationalizePlugin() {
  static QPluginLoader loader(ZOME_STUDIO_PLUGINS "/libPlugin-ZomeRationalize.so");
  QObject* plugin = loader.instance();
  EXPECT_NE(plugin, nullptr) << loader.errorString().toStdString();
  return plugin;
}

template <class R, class... A>
R call(QObject* o, const char* slot, A... args) {
  R r{};
  EXPECT_TRUE(QMetaObject::invokeMethod(o, slot, Qt::DirectConnection, QReturnArgument<R>(QMetaType::typeName(qMetaTypeId<R>()), r), args...)) << slot;
  return r;
}

QTreeWidget* treeWithHeader(QWidget* w, const QString& first) {
  for (QTreeWidget* t : w->findChildren<QTreeWidget*>())
    if (t->headerItem()->text(0) == first) return t;
  return nullptr;
}

// The plugin initialized as the host does, on `store`: its toolbox (null on a failure, reported).
QTabWidget* initializedToolbox(QObject* plugin, studio::ObjectStore& store) {
  PluginFunctions::setObjectStore(&store);
  QSignalSpy spy(plugin, SIGNAL(addToolbox(QString, QWidget*)));
  EXPECT_TRUE(QMetaObject::invokeMethod(plugin, "initializePlugin", Qt::DirectConnection));
  EXPECT_TRUE(QMetaObject::invokeMethod(plugin, "pluginsInitialized", Qt::DirectConnection));
  EXPECT_EQ(spy.count(), 1);
  return spy.count() == 1 ? qobject_cast<QTabWidget*>(qvariant_cast<QWidget*>(spy.at(0).at(1))) : nullptr;
}

void writeDocsImage(QWidget* w, const char* name) {
  if (qgetenv("ZOME_WRITE_DOCS_IMAGES") != "1") return;
  w->resize(760, 900);
  w->show();  // laid out only once shown (offscreen platform)
  QCoreApplication::processEvents();
  EXPECT_TRUE(w->grab().save(QString(ZOME_SOURCE_DIR "/docs/images/") + name)) << name;
}

}  // namespace

TEST(RationalizeDebugger, TabsFollowATracedGrowthAndDrawOverlays) {
  QObject* plugin = rationalizePlugin();
  ASSERT_NE(plugin, nullptr);
  studio::ObjectStore store;
  QTabWidget* tabs = initializedToolbox(plugin, store);
  ASSERT_NE(tabs, nullptr);
  ASSERT_EQ(tabs->count(), 3);
  EXPECT_EQ(tabs->tabText(0), "Grow");
  EXPECT_EQ(tabs->tabText(1), "Debugger");
  EXPECT_EQ(tabs->tabText(2), "Inspector");
  QWidget* debugger = tabs->widget(1);
  auto* history = debugger->findChild<QListWidget*>();
  QTreeWidget* search = treeWithHeader(debugger, "candidate");
  ASSERT_TRUE(history && search);

  auto surface = std::make_unique<studio::SurfaceObject>();
  surface->mesh = zome::readSurface(ZOME_MESHES "/hemisphere_disk.obj");
  surface->name = "hemisphere_disk";
  const int s = store.add(std::move(surface));
  call<bool>(plugin, "setFaces", Q_ARG(int, 60));
  call<bool>(plugin, "setParameter", Q_ARG(QString, "tries"), Q_ARG(double, 1));
  call<bool>(plugin, "setTrace", Q_ARG(bool, true));
  const int model = call<int>(plugin, "start", Q_ARG(int, s));
  ASSERT_GT(model, 0);
  ASSERT_GT(call<int>(plugin, "step", Q_ARG(int, model), Q_ARG(int, 6)), 0);
  EXPECT_EQ(call<int>(plugin, "debugModel"), model);
  // Every closed fill is a history row (the last record stays open until the next step).
  ASSERT_GE(history->count(), 3);
  EXPECT_FALSE(call<QString>(plugin, "fillTrace", Q_ARG(int, model), Q_ARG(int, history->count() - 1)).isEmpty());
  EXPECT_GT(search->topLevelItemCount(), 0) << "the newest fill's search tree";

  // A fill: its winner panels, one polygon each, on the model object.
  auto* object = PluginFunctions::zomeModel(model);
  ASSERT_NE(object, nullptr);
  history->setCurrentRow(2);
  const nlohmann::json fill2 =
      nlohmann::json::parse(call<QString>(plugin, "fillTrace", Q_ARG(int, model), Q_ARG(int, 2)).toStdString());
  ASSERT_TRUE(object->overlays.count("rationalize/fill"));
  EXPECT_EQ(object->overlays["rationalize/fill"].polygons.size(), fill2["winner"]["panels"].size());
  ASSERT_GT(fill2["winner"]["panels"].size(), 0u);

  // A candidate of fill 2 (the debugger shows it now): its corners, ghosted.
  QTreeWidgetItem* row = nullptr;
  for (QTreeWidgetItemIterator it(search); *it && !row; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() >= 0 && !(*it)->text(0).startsWith("×")) row = *it;
  ASSERT_NE(row, nullptr);
  search->setCurrentItem(row);
  ASSERT_TRUE(object->overlays.count("rationalize/ghost"));
  const studio::Overlay& ghost = object->overlays["rationalize/ghost"];
  EXPECT_FALSE(ghost.polygons.empty() && ghost.segments.empty() && ghost.points.empty()) << "the candidate's ghost";
  for (const auto& p : ghost.polygons) EXPECT_GE(p.corners.size(), 3u);
  tabs->setCurrentIndex(1);
  writeDocsImage(tabs, "rationalize_debugger.png");

  // Rewind to fill 2: a new model the debugger follows.
  auto* rewind = debugger->findChild<QPushButton*>();
  ASSERT_TRUE(rewind && rewind->isEnabled());
  rewind->click();
  const int replay = call<int>(plugin, "debugModel");
  EXPECT_GT(replay, model);
  EXPECT_EQ(call<QString>(plugin, "fillTrace", Q_ARG(int, replay), Q_ARG(int, 2)),
            call<QString>(plugin, "fillTrace", Q_ARG(int, model), Q_ARG(int, 2)));
  // Grown to the end: the tabs then show the winning try's whole trace.
  ASSERT_TRUE(call<bool>(plugin, "finish", Q_ARG(int, replay)));
  EXPECT_EQ(call<int>(plugin, "debugModel"), replay);
  EXPECT_GT(history->count(), 3);
  tabs->setCurrentIndex(2);
  tabs->widget(2)->findChild<QTreeWidget*>()->expandAll();

  ASSERT_TRUE(QMetaObject::invokeMethod(plugin, "reset", Qt::DirectConnection));
  delete tabs;
  PluginFunctions::setObjectStore(nullptr);
}

// A faces correction's later growth that cannot grow (a 1 × 4 strip at 3 faces: the first growth
// has 8 panels, and at the larger b0 no panel fits at the start): the studio keeps the whole
// first model, says so in its record, and its model is the one rationalize() gives.
TEST(RationalizePlugin, ALaterGrowthThatCannotStartKeepsTheWholeModelBeforeIt) {
  QObject* plugin = rationalizePlugin();
  ASSERT_NE(plugin, nullptr);
  studio::ObjectStore store;
  std::unique_ptr<QTabWidget> tabs(initializedToolbox(plugin, store));
  ASSERT_NE(tabs, nullptr);

  const std::string path = (std::filesystem::temp_directory_path() / "zome_studio_strip_1x4.obj").string();
  testdata::writeStripObj(path, 4, 1);
  auto surface = std::make_unique<studio::SurfaceObject>();
  surface->mesh = zome::readSurface(path);
  surface->name = "strip";
  const zome::TriMesh mesh = surface->mesh;
  const int s = store.add(std::move(surface));
  call<bool>(plugin, "setFaces", Q_ARG(int, 3));
  call<bool>(plugin, "setParameter", Q_ARG(QString, "tries"), Q_ARG(double, 1));
  const int model = call<int>(plugin, "grow", Q_ARG(int, s));
  ASSERT_GT(model, 0);
  const nlohmann::json report =
      nlohmann::json::parse(call<QString>(plugin, "report", Q_ARG(int, model)).toStdString());
  ASSERT_TRUE(report.contains("facesCorrection")) << report["faces"] << " faces: within 10 % of 3";
  const nlohmann::json& growths = report["facesCorrection"]["growths"];
  ASSERT_GE(growths.size(), 2u);
  EXPECT_TRUE(growths.back().contains("error")) << "the later growth could not grow";
  EXPECT_EQ(report["faces"], growths[0]["faces"]);

  zome::RationalizeOptions o;
  o.faces = 3;
  o.tries = 1;
  const zome::RationalizeResult cli = zome::rationalize(mesh, o);
  ASSERT_TRUE(cli.facesCorrection.has_value());
  EXPECT_EQ(cli.facesCorrection->growths.back().error, growths.back()["error"].get<std::string>());
  EXPECT_EQ(call<QString>(plugin, "modelJson", Q_ARG(int, model)).toStdString(), zome::io::modelToText(cli.model));

  ASSERT_TRUE(QMetaObject::invokeMethod(plugin, "reset", Qt::DirectConnection));
  PluginFunctions::setObjectStore(nullptr);
  std::remove(path.c_str());
}
