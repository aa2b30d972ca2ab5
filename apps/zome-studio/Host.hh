#pragma once
// The assembled host: object store, plugins, `core`, the viewer (the window's central widget, or
// in batch mode a hidden one made on first use), `viewcontrol`, the script engine and, in window
// mode, the main window. main.cc parses the command line and runs one; the GUI tests build the
// same host in-process to click on it (tests/studio/gui).
#include <memory>

#include <QString>
#include <QStringList>

class QWidget;

namespace studio {

class Core;
class MainWindow;
class ObjectStore;
class PluginManager;
class ScriptRunner;
class ViewControl;
class ViewerProxy;

class Host {
public:
  /// Loads the plugins; in window mode (`batch` false) also makes the viewer and the window
  /// (not shown yet).
  explicit Host(bool batch);
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  ObjectStore& store() { return *store_; }
  PluginManager& plugins() { return *plugins_; }
  Core& core() { return *core_; }
  ScriptRunner& scripts() { return *scripts_; }
  /// The window (nullptr in batch mode).
  MainWindow* window() { return window_.get(); }
  /// The viewer widget: the window's, or the hidden batch viewer once made (nullptr before).
  QWidget* viewerWidget() { return viewerWidget_; }

  /// Opens the files (window: as File > Open, dialogs on failure; batch: core.loadObject).
  void openFiles(const QStringList& files);
  /// Batch mode: runs the scripts in order; the exit status (docs/studio.md, "Batch mode exit status").
  int runBatch(const QStringList& scripts);
  /// Window mode: runs the scripts once the event loop runs, then the event loop; its exit code.
  int exec(const QStringList& scripts);

private:
  QWidget* makeViewer();

  bool batch_;
  std::unique_ptr<ObjectStore> store_;
  std::unique_ptr<PluginManager> plugins_;
  std::unique_ptr<Core> core_;
  std::unique_ptr<QWidget> hiddenViewer_;  // batch mode's viewer
  QWidget* viewerWidget_ = nullptr;
  ViewerProxy* viewer_ = nullptr;
  std::unique_ptr<ViewControl> viewControl_;
  std::unique_ptr<ScriptRunner> scripts_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace studio
