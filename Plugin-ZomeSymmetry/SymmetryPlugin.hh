#pragma once
/// @file SymmetryPlugin.hh
/// Plugin-ZomeSymmetry: the per-surface symmetry setting (studio::SurfaceObject::symmetry, a
/// zome::SymmetryOptions) that Plugin-ZomeRationalize grows with. Script object `zomesymmetry`.
/// Fits the plane (zome::fitSymmetryPlane), takes it from numbers or three picked points, refuses
/// plane types 2 and 3 with libzome's reason, and draws the plane, the section S ∩ Σ and the
/// symmetry chain of models grown on the surface. No geometry loops here: all of it is libzome's.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QObject>
#include <QPoint>
#include <QPointer>
#include <QString>
#include <QStringList>

#include "studio/BasePlugin/BaseInterface.hh"
#include "studio/BasePlugin/LoggingInterface.hh"
#include "studio/BasePlugin/MouseInterface.hh"
#include "studio/BasePlugin/PickingInterface.hh"
#include "studio/BasePlugin/ScriptInterface.hh"
#include "studio/BasePlugin/ToolboxInterface.hh"

#include "zome/symmetry.hpp"

namespace zome {
class Surface;
}
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QWidget;

class SymmetryPlugin : public QObject,
                       BaseInterface,
                       ToolboxInterface,
                       LoggingInterface,
                       PickingInterface,
                       MouseInterface,
                       ScriptInterface {
  Q_OBJECT
  Q_INTERFACES(BaseInterface ToolboxInterface LoggingInterface PickingInterface MouseInterface ScriptInterface)
  Q_PLUGIN_METADATA(IID "org.libzome.studio.Plugin-ZomeSymmetry")

public:
  SymmetryPlugin();
  ~SymmetryPlugin() override;
  QString name() override { return QStringLiteral("ZomeSymmetry"); }
  QString description() override {
    return QStringLiteral("Symmetry plane of a surface: fit, set, pick; grows an exactly mirror-symmetric model");
  }

signals:
  void updateView() override;
  void updatedObject(int objectId) override;
  void setSlotDescription(QString slotName, QString slotDescription, QStringList parameters,
                          QStringList descriptions) override;
  void addToolbox(QString name, QWidget* widget) override;
  void log(Logtype type, QString message) override;
  void log(QString message) override;
  void addPickMode(const std::string& mode) override;
  void scriptInfo(QString functionName) override;

private slots:
  void initializePlugin() override;
  void pluginsInitialized() override;
  void slotObjectUpdated(int id) override;
  void slotMouseEvent(QMouseEvent* event) override;
  void slotPickModeChanged(const std::string& mode) override;
  void objectDeleted(int id);
  void fileOpened(int id);
  void slotAllCleared() override;

public slots:
  void noguiSupported() {}
  QString version() override { return QStringLiteral("1.0"); }

  /// Fits Σ to the surface (zome::fitSymmetryPlane) and stores it; returns its residual
  /// (zome::symmetryResidual, relative to the bounding-box diagonal), -1 on error.
  double fitPlane(int surfaceId);
  /// Sets Σ through (px,py,pz) with normal (nx,ny,nz) (normalised); false for bad numbers.
  bool setPlane(int surfaceId, double px, double py, double pz, double nx, double ny, double nz);
  /// {"point":[…],"normal":[…],"type":t,"enabled":b,"residual":r} (point/normal/residual null
  /// while no plane is set: growth then fits one); "" on error.
  QString plane(int surfaceId);
  /// Zome plane type aligned with Σ: 1 only (2 and 3 are refused with libzome's reason).
  bool setPlaneType(int surfaceId, int type);
  /// Switches symmetry mode of the surface's growth on or off.
  bool setEnabled(int surfaceId, bool enabled);

private:
  struct SurfaceState;
  SurfaceState* state(int surfaceId, const char* call);  ///< nullptr (and LOGERR) for a bad id
  const zome::Surface* query(int surfaceId, SurfaceState& s, const char* call);
  bool storePlane(int surfaceId, SurfaceState& s, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                  const char* call);
  void drawPlane(int surfaceId);
  void drawChain(int modelId);
  void dragPlane(QMouseEvent* event);
  void fail(const QString& message);
  // toolbox
  void buildToolbox();
  void updateToolbox();
  int toolboxSurface() const;

  std::map<int, std::unique_ptr<SurfaceState>> surfaces_;
  std::vector<Eigen::Vector3d> picked_;  // points of the "symmetry3" pick so far
  int pickedSurface_ = -1;
  struct Drag {  // the "symmetryMove" drag in progress (surfaceId -1: none)
    enum Kind { Move, TurnU, TurnW } kind = Move;
    int surfaceId = -1;
    QPoint press;
    zome::SymmetryPlane plane;  // at the press
    double length = 0;          // the surface's bounding-box diagonal
  } drag_;
  bool updatingToolbox_ = false;

  QPointer<QWidget> toolbox_;
  QComboBox* surfaceBox_ = nullptr;
  QCheckBox* enabledBox_ = nullptr;
  QComboBox* typeBox_ = nullptr;
  QDoubleSpinBox* spin_[6] = {};
  QLabel* residualLabel_ = nullptr;
  QPushButton* pickButton_ = nullptr;
  QPushButton* moveButton_ = nullptr;
};
