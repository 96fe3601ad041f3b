// lineaSweep: the MPxCommand that inserts a Linea sweep feature (or a pattern of them) into the selected mesh, undoably.
#pragma once

#include <vector>

#include "maya/MObject.h"
#include "maya/MPxCommand.h"
#include "crease_table.h"
#include "mesh_edit.h"

namespace linea_maya {

class LineaSweepCommand : public MPxCommand {
 public:
  static constexpr const char* kName = "lineaSweep";
  static void* creator();
  static MSyntax newSyntax();

  // Parses the flags and the selection, asks Linea for the edits, then redoIt().
  MStatus doIt(const MArgList& args) override;
  // Applies the edits to the host mesh in order, then Linea's creases.
  MStatus redoIt() override;
  // Applies their inverses in reverse order, then the creases from before.
  MStatus undoIt() override;
  // Only a command that changed the mesh joins the undo queue.
  bool isUndoable() const override { return !edits_.empty(); }

 private:
  // Shows every line with displayError and returns a failure holding them.
  static MStatus fail(const std::vector<std::string>& lines);

  MDagPath mesh_;
  std::vector<MeshEdit> edits_;     // one per inserted member, in the order they apply
  std::vector<MeshEdit> inverses_;  // filled as each edit is applied
  CreaseTable creasesBefore_;       // the host's creases, read as redoIt starts
  CreaseTable creasesAfter_;        // Linea's creases after the insertion
};

}  // namespace linea_maya

// The plug-in's entry points, as Maya calls them on loadPlugin / unloadPlugin.
MStatus initializePlugin(MObject obj);
MStatus uninitializePlugin(MObject obj);
