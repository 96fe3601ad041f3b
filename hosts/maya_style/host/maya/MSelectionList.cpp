// MSelectionList: Maya component names resolved against the stand-in scene.
#include "maya/MSelectionList.h"

#include "maya/MArgList.h"
#include "maya/MFnMesh.h"
#include "stand_in_maya.h"

namespace {

// Parses "[a]" or "[a:b]" into the indices a..b.
bool parse_range(const std::string& text, MIntArray& indices) {
  if (text.size() < 3 || text.front() != '[' || text.back() != ']') return false;
  const std::string inside = text.substr(1, text.size() - 2);
  const auto colon = inside.find(':');
  int first = 0, last = 0;
  if (colon == std::string::npos) {
    if (!parse_int_word(inside, first)) return false;
    last = first;
  } else if (!parse_int_word(inside.substr(0, colon), first) ||
             !parse_int_word(inside.substr(colon + 1), last)) {
    return false;
  }
  if (first < 0 || last < first) return false;
  for (int i = first; i <= last; ++i) indices.push_back(i);
  return true;
}

}  // namespace

MStatus MSelectionList::add(const MString& matchString) {
  StandInMaya& maya = StandInMaya::current();
  const auto dot = matchString.find('.');
  const std::string node = matchString.substr(0, dot);
  MDagPath path = maya.dagPathOf(node);
  if (!path.isValid()) return MStatus(MS::kNotFound, matchString + ": no object matches this name");
  if (dot == std::string::npos) return add(path);
  if (path.apiType() != MFn::kMesh)
    return MStatus(MS::kInvalidParameter, matchString + ": " + node + " is not a mesh; only meshes have components");
  const std::string rest = matchString.substr(dot + 1);
  MFn::Type type = MFn::kInvalid;
  std::string range;
  if (rest.rfind("vtx", 0) == 0) {
    type = MFn::kMeshVertComponent;
    range = rest.substr(3);
  } else if (rest.rfind("e", 0) == 0) {
    type = MFn::kMeshEdgeComponent;
    range = rest.substr(1);
  }
  MIntArray indices;
  if (type == MFn::kInvalid || !parse_range(range, indices))
    return MStatus(MS::kInvalidParameter, matchString + ": not a component name (use .vtx[i], .e[i] or .e[i:j])");
  MFnMesh mesh(path);
  const int count = type == MFn::kMeshVertComponent ? mesh.numVertices() : mesh.numEdges();
  if (indices.back() >= count)
    return MStatus(MS::kNotFound, matchString + ": " + node + " has " + std::to_string(count) +
                                      (type == MFn::kMeshVertComponent ? " vertices" : " edges"));
  return add(path, MObject(type, indices));
}

MStatus MSelectionList::add(const MDagPath& object, const MObject& component) {
  if (!object.isValid()) return MStatus(MS::kInvalidParameter, "add: the path is not valid");
  items_.push_back({object, component});
  return MS::kSuccess;
}

MStatus MSelectionList::getDagPath(unsigned int index, MDagPath& dagPath, MObject& component) const {
  if (index >= items_.size())
    return MStatus(MS::kInvalidParameter, "getDagPath: index " + std::to_string(index) + " is past the list's end");
  dagPath = items_[index].path;
  component = items_[index].component;
  return MS::kSuccess;
}

MStatus MSelectionList::getSelectionStrings(MStringArray& strings) const {
  strings.clear();
  for (const Item& item : items_) strings.push_back(selection_string(item.path, item.component));
  return MS::kSuccess;
}

MString selection_string(const MDagPath& path, const MObject& component) {
  MString name = path.partialPathName();
  if (component.isNull()) return name;
  name += component.apiType() == MFn::kMeshVertComponent ? ".vtx[" : ".e[";
  const MIntArray& e = component.elements();
  bool consecutive = true;
  for (std::size_t i = 1; i < e.size(); ++i) consecutive = consecutive && e[i] == e[i - 1] + 1;
  if (consecutive && e.size() > 1) {
    name += std::to_string(e.front()) + ":" + std::to_string(e.back());
  } else {
    for (std::size_t i = 0; i < e.size(); ++i) name += (i ? "," : "") + std::to_string(e[i]);
  }
  return name + "]";
}
