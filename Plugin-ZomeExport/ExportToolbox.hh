#pragma once
// The parts-list toolbox of Plugin-ZomeExport: the chosen model's balls, struts per kind (part
// code, length) and panels per class, at Zometool's own size or at a chosen real height/width
// (every part length scaled), updated when the model or the size changes; and a Save button
// that calls the plugin's script slot save(id, path) (one code path for button and script).
#include <QWidget>

class ExportPlugin;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

class ExportToolbox : public QWidget {
  Q_OBJECT
public:
  explicit ExportToolbox(ExportPlugin* plugin, QWidget* parent = nullptr);

  /// The model shown (-1 = none).
  int currentModel() const;
  /// The text of the table (rows tab-separated), for tests and copying.
  QString tableText() const;

public slots:
  /// An object changed. The current model's table (the parts list runs the validator) is
  /// refreshed at most twice a second while shown, and only when shown: a growing model changes
  /// 20 times a second, and the validator on the GUI thread took CPU from the growth.
  void objectChanged(int id);
  void refreshObjects();
  void refreshTable();

protected:
  void showEvent(QShowEvent* event) override;

private slots:
  void saveClicked();

private:
  ExportPlugin* plugin_;
  QComboBox* models_;
  QComboBox* sizeMode_;
  QLineEdit* size_;
  QLabel* summary_;
  QTableWidget* table_;
  class QTimer* tableTimer_;
  bool tableStale_ = false;  // the current model changed while the toolbox was hidden
};
