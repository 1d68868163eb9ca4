#include "record/foxglove_schemas.h"

#include "record/json_text.h"

namespace alphred::record {
namespace {

std::string Quoted(const std::string& s) {
  JsonText j;
  j.String(s);
  return j.str();
}

std::string Typed(const char* type, const std::string& description) {
  return std::string("{\"type\": \"") + type + "\", \"description\": " + Quoted(description) + "}";
}

std::string Join(std::initializer_list<std::string> properties) {
  std::string s;
  for (const std::string& p : properties) {
    if (!s.empty()) s += ", ";
    s += p;
  }
  return s;
}

std::string Time(const std::string& title, const std::string& description) {
  return SchemaObject(title, description,
                      Join({SchemaProperty("sec", SchemaInteger("whole seconds")),
                            SchemaProperty("nsec", SchemaInteger("nanoseconds, 0 to 999999999"))}));
}

std::string Quaternion(const std::string& description) {
  return SchemaObject("foxglove.Quaternion", description,
                      Join({SchemaProperty("x", SchemaNumber("x")), SchemaProperty("y", SchemaNumber("y")),
                            SchemaProperty("z", SchemaNumber("z")), SchemaProperty("w", SchemaNumber("w"))}));
}

std::string Pose(const std::string& description) {
  return SchemaObject("foxglove.Pose", description,
                      Join({SchemaProperty("position", SchemaXyz("foxglove.Vector3", "position in the entity's frame, m")),
                            SchemaProperty("orientation", Quaternion("orientation in the entity's frame"))}));
}

std::string Color(const std::string& description) {
  return SchemaObject("foxglove.Color", description,
                      Join({SchemaProperty("r", SchemaNumber("red, 0 to 1")),
                            SchemaProperty("g", SchemaNumber("green, 0 to 1")),
                            SchemaProperty("b", SchemaNumber("blue, 0 to 1")),
                            SchemaProperty("a", SchemaNumber("alpha, 0 to 1"))}));
}

std::string Shape(const char* title, const std::string& description) {
  return SchemaObject(title, description,
                      Join({SchemaProperty("pose", Pose("centre and orientation")),
                            SchemaProperty("size", SchemaXyz("foxglove.Vector3", "full extent along each axis, m")),
                            SchemaProperty("color", Color("colour"))}));
}

std::string Line() {
  const std::string point = SchemaXyz("foxglove.Point3", "a point in the line's frame, m");
  return SchemaObject(
      "foxglove.LinePrimitive", "points joined by lines",
      Join({SchemaProperty("type", SchemaInteger("0 LINE_STRIP, 1 LINE_LOOP, 2 LINE_LIST")),
            SchemaProperty("pose", Pose("origin of the points")),
            SchemaProperty("thickness", SchemaNumber("line width (m, or pixels when scale_invariant)")),
            SchemaProperty("scale_invariant", SchemaBool("thickness in screen pixels")),
            SchemaProperty("points", SchemaArray(point, "the points")),
            SchemaProperty("color", Color("colour of the whole line")),
            SchemaProperty("colors", SchemaArray(Color("colour of a point"), "per-point colours (empty: color)")),
            SchemaProperty("indices", SchemaArray(SchemaInteger("index into points"), "empty: every point in order"))}));
}

std::string EmptyList(const char* what) {
  return SchemaArray("{\"type\": \"object\"}", std::string(what) + " (alphred writes none)");
}

}  // namespace

std::string SchemaNumber(const std::string& description) { return Typed("number", description); }
std::string SchemaInteger(const std::string& description) { return Typed("integer", description); }
std::string SchemaString(const std::string& description) { return Typed("string", description); }
std::string SchemaBool(const std::string& description) { return Typed("boolean", description); }

std::string SchemaXyz(const std::string& title, const std::string& description) {
  return SchemaObject(title, description,
                      Join({SchemaProperty("x", SchemaNumber("x")), SchemaProperty("y", SchemaNumber("y")),
                            SchemaProperty("z", SchemaNumber("z"))}));
}

std::string SchemaArray(const std::string& items, const std::string& description) {
  return "{\"type\": \"array\", \"items\": " + items + ", \"description\": " + Quoted(description) + "}";
}

std::string SchemaObject(const std::string& title, const std::string& description, const std::string& properties) {
  return "{\"title\": " + Quoted(title) + ", \"description\": " + Quoted(description) +
         ", \"type\": \"object\", \"properties\": {" + properties + "}}";
}

std::string SchemaProperty(const std::string& name, const std::string& schema) { return Quoted(name) + ": " + schema; }

std::string FrameTransformsSchema() {
  const std::string transform = SchemaObject(
      "foxglove.FrameTransform", "the pose of the child frame in the parent frame",
      Join({SchemaProperty("timestamp", Time("time", "when the transform holds")),
            SchemaProperty("parent_frame_id", SchemaString("parent frame")),
            SchemaProperty("child_frame_id", SchemaString("child frame")),
            SchemaProperty("translation", SchemaXyz("foxglove.Vector3", "child origin in the parent frame, m")),
            SchemaProperty("rotation", Quaternion("child orientation in the parent frame"))}));
  return SchemaObject(kFrameTransformsSchemaName, "transforms between frames, all at one time",
                      SchemaProperty("transforms", SchemaArray(transform, "the transforms")));
}

std::string SceneUpdateSchema() {
  const std::string deletion = SchemaObject(
      "foxglove.SceneEntityDeletion", "removes entities published earlier on the topic",
      Join({SchemaProperty("timestamp", Time("time", "entities older than this are removed")),
            SchemaProperty("type", SchemaInteger("0 MATCHING_ID, 1 ALL")),
            SchemaProperty("id", SchemaString("the entity's id for MATCHING_ID"))}));
  const std::string key_value = SchemaObject(
      "foxglove.KeyValuePair", "a key and its value",
      Join({SchemaProperty("key", SchemaString("key")), SchemaProperty("value", SchemaString("value"))}));
  const std::string entity = SchemaObject(
      "foxglove.SceneEntity", "a visual element made of primitives sharing one frame",
      Join({SchemaProperty("timestamp", Time("time", "time of the entity")),
            SchemaProperty("frame_id", SchemaString("frame of the primitives")),
            SchemaProperty("id", SchemaString("replaces an entity of the same id on the topic")),
            SchemaProperty("lifetime", Time("duration", "removed after this long; zero: kept until replaced")),
            SchemaProperty("frame_locked", SchemaBool("follows frame_id as it moves")),
            SchemaProperty("metadata", SchemaArray(key_value, "user metadata")),
            SchemaProperty("arrows", EmptyList("arrow primitives")),
            SchemaProperty("cubes", SchemaArray(Shape("foxglove.CubePrimitive", "a box"), "box primitives")),
            SchemaProperty("spheres", SchemaArray(Shape("foxglove.SpherePrimitive", "an ellipsoid (size: diameters)"),
                                                  "sphere primitives")),
            SchemaProperty("cylinders", EmptyList("cylinder primitives")),
            SchemaProperty("lines", SchemaArray(Line(), "line primitives")),
            SchemaProperty("triangles", EmptyList("triangle-list primitives")),
            SchemaProperty("texts", EmptyList("text primitives")),
            SchemaProperty("models", EmptyList("model primitives"))}));
  return SchemaObject(kSceneUpdateSchemaName, "an update of the entities of a 3D scene",
                      Join({SchemaProperty("deletions", SchemaArray(deletion, "entities to remove")),
                            SchemaProperty("entities", SchemaArray(entity, "entities to add or replace"))}));
}

}  // namespace alphred::record
