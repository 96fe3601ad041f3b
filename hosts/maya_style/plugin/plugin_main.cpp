// The plug-in's entry points: lineaSweep registered with its creator and syntax.
#include "linea_sweep_command.h"
#include "maya/MFnPlugin.h"

MStatus initializePlugin(MObject obj) {
  MFnPlugin plugin(obj, "Linea", "0.1", "Any");
  return plugin.registerCommand(linea_maya::LineaSweepCommand::kName, linea_maya::LineaSweepCommand::creator,
                                linea_maya::LineaSweepCommand::newSyntax);
}

MStatus uninitializePlugin(MObject obj) {
  MFnPlugin plugin(obj);
  return plugin.deregisterCommand(linea_maya::LineaSweepCommand::kName);
}
