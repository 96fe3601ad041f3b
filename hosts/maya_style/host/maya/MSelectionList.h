// The stand-in of Maya's MSelectionList: shapes and their vertex or edge components, in selection order.
#pragma once

#include <vector>

#include "maya/MObject.h"
#include "maya/MStatus.h"

class MSelectionList {
 public:
  // Adds "pPlane1", "curve1", "pPlane1.vtx[3]", "pPlane1.e[35:40]" (Maya's
  // component names); fails, adding nothing, for a name the scene lacks or
  // an index its mesh does not have.
  MStatus add(const MString& matchString);
  MStatus add(const MDagPath& object, const MObject& component = MObject());
  unsigned int length() const { return static_cast<unsigned int>(items_.size()); }
  bool isEmpty() const { return items_.empty(); }
  MStatus getDagPath(unsigned int index, MDagPath& dagPath, MObject& component) const;
  MStatus getSelectionStrings(MStringArray& strings) const;
  void clear() { items_.clear(); }

 private:
  struct Item {
    MDagPath path;
    MObject component;
  };
  std::vector<Item> items_;
};

// Maya's name for a selection item: "pPlane1.e[35:40]", "pPlane1.vtx[3,5]", "curve1".
MString selection_string(const MDagPath& path, const MObject& component);
