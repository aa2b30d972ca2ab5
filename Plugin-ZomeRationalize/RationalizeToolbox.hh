#pragma once
/// @file RationalizeToolbox.hh
/// The Rationalize toolbox: the scale (target faces, b0, real height or width), the engine
/// parameters (one spin box per row of zome::parameters(), with its range, default and help), the
/// seed, and the growth controls. Widgets only: every action is a signal the plugin handles by
/// calling its own script slot (one code path for buttons and scripts).
#include <map>
#include <string>
#include <vector>

#include <QLabel>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QCheckBox;
class QPushButton;

namespace zome {
struct RationalizeOptions;
}

class RationalizeToolbox : public QWidget {
  Q_OBJECT
public:
  explicit RationalizeToolbox(QWidget* parent = nullptr);

  /// Shows `o` in the widgets (without emitting parameterChanged).
  void showOptions(const zome::RationalizeOptions& o);
  void setStatus(const QString& text) { status_->setText(text); }
  void setFigures(const QString& text) { figures_->setText(text); }
  void setSeedText(const QString& text) { seed_->setText(text); }
  /// Grow, Step... enabled when idle; Pause/Resume/Cancel while growing.
  void setGrowing(bool growing, bool paused);
  /// The shortcuts (Ctrl+G, ...) fire only while their parent widget is visible, and the toolbox
  /// is hidden whenever another toolbox page or tab shows: give them the window instead.
  void attachShortcuts(QWidget* window);
  int stepCount() const;
  /// Reflects the pick mode (the Pick seed button stays down while "seed" picking is on).
  void setPicking(bool on);
  bool fieldShown() const;
  bool distanceShown() const;
  /// Reflects setTrace (without emitting traceToggled).
  void setTraceChecked(bool on);

signals:
  /// A table parameter changed (name as in zome::parameters()).
  void parameterChanged(QString name, double value);
  /// The scale kind or value changed: kind "faces", "scale", "height" or "width".
  void scaleChanged(QString kind, double value);
  void pickSeedRequested(bool on);
  void centreSeedRequested();
  void showFieldToggled(bool on);
  void showDistanceToggled(bool on);
  void growRequested();
  void pauseRequested();
  void resumeRequested();
  void stepRequested(int n);
  void cancelRequested();
  void resetRequested();
  void exportRequested();
  /// "record trace": feed the Debugger and Inspector tabs (the plugin's setTrace).
  void traceToggled(bool on);

private:
  QPushButton* button(const QString& text, const QString& shortcut, QWidget* parent);
  void addParameterRows(class QFormLayout* form);
  void emitScale();

  QComboBox* scaleKind_ = nullptr;
  QDoubleSpinBox* scaleValue_ = nullptr;
  std::map<std::string, QWidget*> editors_;
  QPushButton *pick_ = nullptr, *grow_ = nullptr, *pause_ = nullptr, *resume_ = nullptr, *step_ = nullptr,
              *stepN_ = nullptr, *cancel_ = nullptr, *reset_ = nullptr, *export_ = nullptr;
  QSpinBox* stepCount_ = nullptr;
  QCheckBox *showField_ = nullptr, *showDistance_ = nullptr, *trace_ = nullptr;
  QLabel *status_ = nullptr, *figures_ = nullptr, *seed_ = nullptr;
  std::vector<class QShortcut*> shortcuts_;  // parented to their group box, or to the window
  bool updating_ = false;
};
