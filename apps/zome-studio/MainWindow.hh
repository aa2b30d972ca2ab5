#pragma once
// The "Zome Studio" window: viewer in the centre, docks for the object list, the plugins'
// toolboxes (Ctrl+T) and the log (Ctrl+L); File menu (Open Ctrl+O, Save Ctrl+S, recent files,
// snapshot on Print), drag and drop, job progress with Cancel in the status bar; the window
// state and recent files are kept with QSettings.
#include <map>

#include <QMainWindow>
#include <QString>

#include "studio/BasePlugin/LoggingInterface.hh"

class QDockWidget;
class QListWidget;
class QListWidgetItem;
class QMenu;
class QProgressBar;
class QPushButton;
class QTextEdit;
class QToolBox;
class QWidget;

namespace studio {

class Core;
class ObjectStore;
class PluginManager;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  /// `viewer` is the central widget (nullptr: a placeholder when built without the viewer).
  MainWindow(Core& core, ObjectStore& store, PluginManager& plugins, QWidget* viewer);
  ~MainWindow() override;

  /// Opens a file as File > Open does (a dialog on failure); adds it to the recent files.
  int openFile(const QString& path);

  /// Settings key of the recent files (OpenFlipper's), and how many are kept.
  static constexpr const char* kRecentFilesKey = "Core/File/RecentFiles";
  static constexpr int kMaxRecent = 15;

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private slots:
  void open();
  void save();
  void snapshot();
  void appendLog(Logtype type, QString source, QString message);
  void refreshObjects();
  void objectItemChanged(QListWidgetItem* item);
  void addToolbox(QString pluginName, QString name, QWidget* widget);
  void addPickMode(QString mode);
  void jobStarted(QString jobId, QString description, int min, int max);
  void jobState(QString jobId, int value);
  void jobFinished(QString jobId);

private:
  void buildMenus();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  int selectedObject() const;

  Core& core_;
  ObjectStore& store_;
  PluginManager& plugins_;
  QWidget* viewer_ = nullptr;
  QListWidget* objectList_ = nullptr;
  QToolBox* toolbox_ = nullptr;
  QDockWidget* toolboxDock_ = nullptr;
  QDockWidget* logDock_ = nullptr;
  QTextEdit* log_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* pickMenu_ = nullptr;
  struct JobWidgets {
    QWidget* box = nullptr;
    QProgressBar* bar = nullptr;
  };
  std::map<QString, JobWidgets> jobs_;
  bool refreshing_ = false;
};

}  // namespace studio
