#include "ExportToolbox.hh"

#include <exception>

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "ExportPlugin.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/io/bom.hpp"
#include "zome/io/exporters.hpp"
#include "zome/io/physical.hpp"

ExportToolbox::ExportToolbox(ExportPlugin* plugin, QWidget* parent) : QWidget(parent), plugin_(plugin) {
  tableTimer_ = new QTimer(this);
  tableTimer_->setSingleShot(true);
  tableTimer_->setInterval(500);
  connect(tableTimer_, &QTimer::timeout, this, &ExportToolbox::refreshTable);
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  models_ = new QComboBox;
  form->addRow(QStringLiteral("Model"), models_);
  sizeMode_ = new QComboBox;
  sizeMode_->addItem(QStringLiteral("Zometool parts (own size)"), QString());
  sizeMode_->addItem(QStringLiteral("Real height (world Y)"), QStringLiteral("height"));
  sizeMode_->addItem(QStringLiteral("Real width (world X)"), QStringLiteral("width"));
  form->addRow(QStringLiteral("Size"), sizeMode_);
  size_ = new QLineEdit(QStringLiteral("1m"));
  size_->setToolTip(QStringLiteral("A length with a unit: 1.4m, 80cm, 1400mm, 30in"));
  size_->setEnabled(false);
  form->addRow(QStringLiteral("Length"), size_);
  layout->addLayout(form);
  summary_ = new QLabel;
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 4);
  table_->setHorizontalHeaderLabels({"Part", "Code / edges", "Count", "Length (mm)"});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(table_, 1);
  auto* save = new QPushButton(QStringLiteral("Save as..."));
  layout->addWidget(save);

  connect(models_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &ExportToolbox::refreshTable);
  connect(sizeMode_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    size_->setEnabled(!sizeMode_->currentData().toString().isEmpty());
    refreshTable();
  });
  connect(size_, &QLineEdit::textChanged, this, &ExportToolbox::refreshTable);
  connect(save, &QPushButton::clicked, this, &ExportToolbox::saveClicked);
  refreshObjects();
}

int ExportToolbox::currentModel() const { return models_->currentIndex() < 0 ? -1 : models_->currentData().toInt(); }

void ExportToolbox::objectChanged(int id) {
  if (models_->findData(id) < 0) {
    refreshObjects();
  } else if (id == currentModel()) {
    if (!isVisible()) tableStale_ = true;
    else if (!tableTimer_->isActive()) tableTimer_->start();
  }
}

void ExportToolbox::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (tableStale_) refreshTable();
}

void ExportToolbox::refreshObjects() {
  const int current = currentModel();
  const QSignalBlocker block(models_);
  models_->clear();
  for (int id : PluginFunctions::objectIds(DATA_ZOME_MODEL))
    models_->addItem(QString("%1  %2").arg(id).arg(PluginFunctions::getObject(id)->name), id);
  const int index = models_->findData(current);
  models_->setCurrentIndex(index >= 0 ? index : models_->count() - 1);
  refreshTable();
}

void ExportToolbox::refreshTable() {
  tableStale_ = false;
  table_->setRowCount(0);
  studio::ZomeModelObject* object = PluginFunctions::zomeModel(currentModel());
  if (!object) {
    summary_->setText(QStringLiteral("No Zome model loaded."));
    return;
  }
  zome::io::PartsList parts;
  double scale = 1;
  try {
    parts = zome::io::partsList(object->model);
    const QString axis = sizeMode_->currentData().toString();
    if (!axis.isEmpty()) {
      const double metres = zome::io::parseLengthMetres(size_->text().toStdString(), axis.toStdString());
      scale = zome::io::partsScaleForSize(parts.size, axis == "width" ? zome::io::SizeAxis::Width : zome::io::SizeAxis::Height,
                                          metres);
    }
  } catch (const std::exception& e) {
    summary_->setText(QString::fromUtf8(e.what()));
    return;
  }
  auto addRow = [this](const QString& part, const QString& code, int count, const QString& length) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    table_->setItem(row, 0, new QTableWidgetItem(part));
    table_->setItem(row, 1, new QTableWidgetItem(code));
    table_->setItem(row, 2, new QTableWidgetItem(QString::number(count)));
    table_->setItem(row, 3, new QTableWidgetItem(length));
  };
  addRow(QStringLiteral("ball"), QString::fromStdString(zome::io::ballPartCode()), parts.balls, QString());
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < zome::kNumLengths; ++l) {
      const zome::StrutKind kind{(zome::Color)c, l};
      if (parts.struts[kind.index()] == 0) continue;
      addRow(QString::fromStdString(kind.name() + " " + zome::io::strutKindDescription(kind)),
             QString::fromStdString(zome::io::strutPartCode(kind)), parts.struts[kind.index()],
             QString::number(zome::io::strutMillimetres(kind) * scale, 'f', 1));
    }
  for (const zome::io::PanelCount& p : parts.panels)
    addRow(QString::fromStdString(p.name), QString::fromStdString((p.corners == 3 ? "triangle " : "quad ") + p.edges), p.count,
           QString());
  table_->resizeColumnsToContents();
  summary_->setText(QString("%1 balls, %2 struts, %3 panels; real size %4 wide × %5 high × %6 deep%7")
                        .arg(parts.balls)
                        .arg(parts.strutTotal)
                        .arg(parts.panelTotal())
                        .arg(QString::fromStdString(zome::io::formatMillimetres(parts.size.widthMm() * scale)))
                        .arg(QString::fromStdString(zome::io::formatMillimetres(parts.size.heightMm() * scale)))
                        .arg(QString::fromStdString(zome::io::formatMillimetres(parts.size.depthMm() * scale)))
                        .arg(scale == 1 ? QString(" (Zometool parts)") : QString(" (parts scaled × %1)").arg(scale, 0, 'g', 4)));
}

QString ExportToolbox::tableText() const {
  QStringList rows{summary_->text()};
  for (int r = 0; r < table_->rowCount(); ++r) {
    QStringList cells;
    for (int c = 0; c < table_->columnCount(); ++c) cells << (table_->item(r, c) ? table_->item(r, c)->text() : QString());
    rows << cells.join('\t');
  }
  return rows.join('\n');
}

void ExportToolbox::saveClicked() {
  const int id = currentModel();
  if (id < 0) return;
  QString filter;
  const QString path =
      QFileDialog::getSaveFileName(this, QStringLiteral("Save Zome model"), QString(), plugin_->getSaveFilters(), &filter);
  if (path.isEmpty()) return;
  // The chosen filter decides the format when the name's extension names another one or none
  // (e.g. the struts filter with "model.obj"); otherwise the extension does, as for the script slot.
  const zome::io::ExportFormat* byName = zome::io::exportFormatForPath(path.toStdString());
  for (const zome::io::ExportFormat& f : zome::io::exportFormats())
    if (filter.startsWith(QString::fromStdString(f.filterName) + " (") && byName != &f) {
      plugin_->saveFormat(id, QString::fromStdString(f.key), path);
      return;
    }
  plugin_->save(id, path);
}
