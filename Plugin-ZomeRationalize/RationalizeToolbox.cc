#include "RationalizeToolbox.hh"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QVBoxLayout>

#include "zome/parameters.hpp"
#include "zome/rationalize.hpp"

namespace {

// The scale rows are shown as one "scale by" choice, not four spin boxes; these never get one.
bool isScaleOrHidden(const std::string& name) {
  return name == "faces" || name == "scale" || name == "heightMetres" || name == "widthMetres" ||
         name == "progressInterval" || name == "maxSteps";
}

// Spin boxes hold ints: a table's unbounded integer range is shown up to the widget's limit.
int spinLimit(double v) { return (int)std::clamp(v, -2147483647.0, 2147483647.0); }

}  // namespace

QPushButton* RationalizeToolbox::button(const QString& text, const QString& shortcut, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  if (!shortcut.isEmpty()) {
    b->setToolTip(QString("%1 (%2)").arg(text, shortcut));
    // Application-wide: the toolbox need not have the focus (the viewer usually has it). A
    // shortcut only fires while its parent is visible: attachShortcuts moves them to the window.
    auto* sc = new QShortcut(QKeySequence(shortcut), parent, nullptr, nullptr, Qt::ApplicationShortcut);
    QObject::connect(sc, &QShortcut::activated, b, &QPushButton::click);
    shortcuts_.push_back(sc);
  }
  return b;
}

void RationalizeToolbox::attachShortcuts(QWidget* window) {
  if (!window || window == this) return;
  for (QShortcut* sc : shortcuts_) sc->setParent(window);
}

RationalizeToolbox::RationalizeToolbox(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  auto* scaleBox = new QGroupBox("Scale", this);
  auto* scaleForm = new QFormLayout(scaleBox);
  scaleKind_ = new QComboBox(scaleBox);
  scaleKind_->addItem("target faces", "faces");
  scaleKind_->addItem("b0 (world length)", "scale");
  scaleKind_->addItem("real height (m)", "height");
  scaleKind_->addItem("real width (m)", "width");
  scaleValue_ = new QDoubleSpinBox(scaleBox);
  scaleValue_->setDecimals(4);
  scaleValue_->setRange(0.0001, 1e7);
  scaleForm->addRow("scale by", scaleKind_);
  scaleForm->addRow("value", scaleValue_);
  connect(scaleKind_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { emitScale(); });
  connect(scaleValue_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { emitScale(); });
  layout->addWidget(scaleBox);

  auto* paramBox = new QGroupBox("Engine", this);
  auto* form = new QFormLayout(paramBox);
  addParameterRows(form);
  layout->addWidget(paramBox);

  auto* seedBox = new QGroupBox("Seed", this);
  auto* seedLayout = new QGridLayout(seedBox);
  pick_ = button("Pick seed", "Ctrl+Shift+S", seedBox);
  pick_->setCheckable(true);
  auto* centre = button("Harmonic centre", "", seedBox);
  showField_ = new QCheckBox("show G", seedBox);
  seed_ = new QLabel("seed: harmonic centre", seedBox);
  seedLayout->addWidget(pick_, 0, 0);
  seedLayout->addWidget(centre, 0, 1);
  seedLayout->addWidget(showField_, 1, 0);
  seedLayout->addWidget(seed_, 2, 0, 1, 2);
  connect(pick_, &QPushButton::toggled, this, &RationalizeToolbox::pickSeedRequested);
  connect(centre, &QPushButton::clicked, this, &RationalizeToolbox::centreSeedRequested);
  connect(showField_, &QCheckBox::toggled, this, &RationalizeToolbox::showFieldToggled);
  layout->addWidget(seedBox);

  auto* growBox = new QGroupBox("Growth", this);
  auto* g = new QGridLayout(growBox);
  grow_ = button("Grow", "Ctrl+G", growBox);
  pause_ = button("Pause", "Ctrl+P", growBox);
  resume_ = button("Resume", "Ctrl+R", growBox);
  step_ = button("Step", "Ctrl+.", growBox);
  stepN_ = button("Step N", "Ctrl+Shift+.", growBox);
  stepCount_ = new QSpinBox(growBox);
  stepCount_->setRange(1, 100000);
  stepCount_->setValue(10);
  cancel_ = button("Cancel", "Ctrl+K", growBox);
  reset_ = button("Reset", "Ctrl+Shift+R", growBox);
  export_ = button("Export...", "Ctrl+E", growBox);
  showDistance_ = new QCheckBox("show distance to model", growBox);
  g->addWidget(grow_, 0, 0);
  g->addWidget(pause_, 0, 1);
  g->addWidget(resume_, 0, 2);
  g->addWidget(step_, 1, 0);
  g->addWidget(stepN_, 1, 1);
  g->addWidget(stepCount_, 1, 2);
  g->addWidget(cancel_, 2, 0);
  g->addWidget(reset_, 2, 1);
  g->addWidget(export_, 2, 2);
  g->addWidget(showDistance_, 3, 0, 1, 3);
  trace_ = new QCheckBox("record trace (Debugger, Inspector tabs; slower)", growBox);
  trace_->setObjectName("recordTrace");
  g->addWidget(trace_, 4, 0, 1, 3);
  connect(trace_, &QCheckBox::toggled, this, &RationalizeToolbox::traceToggled);
  connect(grow_, &QPushButton::clicked, this, &RationalizeToolbox::growRequested);
  connect(pause_, &QPushButton::clicked, this, &RationalizeToolbox::pauseRequested);
  connect(resume_, &QPushButton::clicked, this, &RationalizeToolbox::resumeRequested);
  connect(step_, &QPushButton::clicked, this, [this] { emit stepRequested(1); });
  connect(stepN_, &QPushButton::clicked, this, [this] { emit stepRequested(stepCount_->value()); });
  connect(cancel_, &QPushButton::clicked, this, &RationalizeToolbox::cancelRequested);
  connect(reset_, &QPushButton::clicked, this, &RationalizeToolbox::resetRequested);
  connect(export_, &QPushButton::clicked, this, &RationalizeToolbox::exportRequested);
  connect(showDistance_, &QCheckBox::toggled, this, &RationalizeToolbox::showDistanceToggled);
  layout->addWidget(growBox);

  status_ = new QLabel("idle", this);
  // Its text changes at every live refresh: a size that does not follow the text keeps each
  // change from relaying out (and repainting) the whole toolbox area.
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  status_->setMinimumWidth(0);
  figures_ = new QLabel(this);
  figures_->setWordWrap(true);
  figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);
  layout->addWidget(figures_);
  layout->addStretch(1);
  setGrowing(false, false);
}

void RationalizeToolbox::addParameterRows(QFormLayout* form) {
  for (const zome::Parameter& p : zome::parameters()) {
    if (isScaleOrHidden(p.name)) continue;
    const QString name = QString::fromLatin1(p.name);
    QWidget* editor = nullptr;
    if (p.kind == zome::ParameterKind::Bool) {
      auto* box = new QCheckBox(this);
      connect(box, &QCheckBox::toggled, this, [this, name](bool on) {
        if (!updating_) emit parameterChanged(name, on ? 1 : 0);
      });
      editor = box;
    } else if (p.kind == zome::ParameterKind::Int) {
      auto* box = new QSpinBox(this);
      // 0 with a meaning (threads 0 = all cores) is the spin box's special value.
      box->setRange(p.zeroMeans ? 0 : spinLimit(p.minExclusive ? p.min + 1 : p.min), spinLimit(p.max));
      if (p.zeroMeans) box->setSpecialValueText(QString::fromLatin1(p.zeroMeans));
      connect(box, QOverload<int>::of(&QSpinBox::valueChanged), this, [this, name](int v) {
        if (!updating_) emit parameterChanged(name, v);
      });
      editor = box;
    } else {
      auto* box = new QDoubleSpinBox(this);
      box->setDecimals(3);
      box->setSingleStep(p.max - p.min <= 1 ? 0.05 : 0.1);
      box->setRange(p.zeroMeans ? 0 : (p.minExclusive ? p.min + 0.001 : p.min), std::isfinite(p.max) ? p.max : 1e9);
      if (p.zeroMeans) box->setSpecialValueText(QString::fromLatin1(p.zeroMeans));
      connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this, name](double v) {
        if (!updating_) emit parameterChanged(name, v);
      });
      editor = box;
    }
    editor->setObjectName(name);
    editor->setToolTip(QString::fromStdString(p.describe()));
    std::string label = p.name;
    if (*p.unit) label += std::string(" (") + p.unit + ")";
    form->addRow(QString::fromStdString(label), editor);
    editors_[p.name] = editor;
  }
}

void RationalizeToolbox::showOptions(const zome::RationalizeOptions& o) {
  updating_ = true;
  for (auto& [name, editor] : editors_) {
    const double v = zome::getParameter(o, name);
    if (auto* c = qobject_cast<QCheckBox*>(editor)) c->setChecked(v != 0);
    else if (auto* i = qobject_cast<QSpinBox*>(editor)) i->setValue((int)v);
    else if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) d->setValue(v);
  }
  int kind = 0;
  double value = o.targetFaces();
  if (o.scale > 0) kind = 1, value = o.scale;
  else if (o.heightMetres > 0) kind = 2, value = o.heightMetres;
  else if (o.widthMetres > 0) kind = 3, value = o.widthMetres;
  scaleKind_->setCurrentIndex(kind);
  scaleValue_->setValue(value);
  updating_ = false;
}

void RationalizeToolbox::emitScale() {
  if (updating_) return;
  emit scaleChanged(scaleKind_->currentData().toString(), scaleValue_->value());
}

void RationalizeToolbox::setGrowing(bool growing, bool paused) {
  grow_->setEnabled(!growing);
  step_->setEnabled(!growing || paused);
  stepN_->setEnabled(!growing || paused);
  pause_->setEnabled(growing && !paused);
  resume_->setEnabled(growing && paused);
  cancel_->setEnabled(growing);
  reset_->setEnabled(!growing);
  export_->setEnabled(!growing);
}

int RationalizeToolbox::stepCount() const { return stepCount_->value(); }
bool RationalizeToolbox::fieldShown() const { return showField_->isChecked(); }
bool RationalizeToolbox::distanceShown() const { return showDistance_->isChecked(); }

void RationalizeToolbox::setPicking(bool on) {
  const bool old = pick_->blockSignals(true);
  pick_->setChecked(on);
  pick_->blockSignals(old);
}

void RationalizeToolbox::setTraceChecked(bool on) {
  const bool old = trace_->blockSignals(true);
  trace_->setChecked(on);
  trace_->blockSignals(old);
}
