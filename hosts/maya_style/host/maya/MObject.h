// The stand-in of Maya's MObject (as a component: its kind and element indices) and MDagPath (a named shape).
#pragma once

#include <utility>

#include "maya/MTypes.h"

// A component of a shape, or null for "the whole object".
class MObject {
 public:
  MObject() = default;
  MObject(MFn::Type type, MIntArray elements) : type_(type), elements_(std::move(elements)) {}
  MFn::Type apiType() const { return type_; }
  bool isNull() const { return type_ == MFn::kInvalid; }
  const MIntArray& elements() const { return elements_; }

 private:
  MFn::Type type_ = MFn::kInvalid;
  MIntArray elements_;
};

// A path to a shape in the scene: its name and what it is.
class MDagPath {
 public:
  MDagPath() = default;
  MDagPath(MString name, MFn::Type type) : name_(std::move(name)), type_(type) {}
  MString fullPathName() const { return "|" + name_; }
  MString partialPathName() const { return name_; }
  MFn::Type apiType() const { return type_; }
  bool isValid() const { return type_ != MFn::kInvalid; }

 private:
  MString name_;
  MFn::Type type_ = MFn::kInvalid;
};

// The stand-in of MFnSingleIndexedComponent: reads a component's indices.
class MFnSingleIndexedComponent {
 public:
  explicit MFnSingleIndexedComponent(const MObject& component) : component_(component) {}
  MFn::Type componentType() const { return component_.apiType(); }
  int elementCount() const { return static_cast<int>(component_.elements().size()); }
  void getElements(MIntArray& elements) const { elements = component_.elements(); }

 private:
  MObject component_;
};
