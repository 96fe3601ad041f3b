// The MeshLab 2020.09 filter plug-in: Linea's sweep features and patterns on the current layer.
#pragma once

#include <common/interfaces.h>

#include <QStringList>

class FilterLineaPlugin : public QObject, public MeshFilterInterface {
  Q_OBJECT
  MESHLAB_PLUGIN_IID_EXPORTER(MESH_FILTER_INTERFACE_IID)
  Q_INTERFACES(MeshFilterInterface)

 public:
  enum { FP_LINEA_SWEEP, FP_LINEA_PATTERN };

  FilterLineaPlugin();

  QString pluginName() const override;
  QString filterName(FilterIDType filter) const override;
  QString filterInfo(FilterIDType filter) const override;
  FilterClass getClass(QAction* action) override;
  FILTER_ARITY filterArity(QAction* action) const override;
  int getPreConditions(QAction* action) const override;
  int postCondition(QAction* action) const override;
  using MeshFilterInterface::initParameterSet;
  void initParameterSet(QAction* action, MeshDocument& document, RichParameterList& list) override;
  bool applyFilter(QAction* action, MeshDocument& document, const RichParameterList& list,
                   vcg::CallBackPos* progress) override;

 private:
  // Sets the filter's error message (MeshLab's window shows it) and logs
  // every line (meshlabserver prints the log, not the message); returns false.
  bool fail(const QString& headline, const QStringList& lines);
};
