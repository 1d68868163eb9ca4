// JSON Schemas ("jsonschema" schema encoding) of the two Foxglove message types alphred's logs
// use, with Foxglove's schema names and field names so that Foxglove's 3D panel recognises
// them (foxglove.FrameTransforms: the frame tree; foxglove.SceneUpdate: entities made of
// primitives). Only the fields alphred writes are described; the messages are JSON ("json"
// message encoding). Field layout:
//   time / duration  {sec: integer, nsec: integer 0..999999999}
//   Vector3, Point3  {x, y, z}          Quaternion {x, y, z, w}
//   Pose {position: Vector3, orientation: Quaternion}   Color {r, g, b, a} in [0, 1]
//   FrameTransforms {transforms: [{timestamp, parent_frame_id, child_frame_id, translation,
//                    rotation}]}  (translation / rotation: child frame in the parent frame)
//   SceneUpdate {deletions: [{timestamp, type: 0 matching id | 1 all, id}],
//                entities: [{timestamp, frame_id, id, lifetime, frame_locked, metadata:
//                [{key, value}], arrows, cubes: [{pose, size, color}], spheres: [{pose, size,
//                color}], cylinders, lines: [{type: 0 strip | 1 loop | 2 list, pose, thickness,
//                scale_invariant, points, color, colors, indices}], triangles, texts, models}]}
#pragma once

#include <string>

namespace alphred::record {

inline constexpr const char* kFrameTransformsSchemaName = "foxglove.FrameTransforms";
inline constexpr const char* kSceneUpdateSchemaName = "foxglove.SceneUpdate";

std::string FrameTransformsSchema();
std::string SceneUpdateSchema();

// Schema fragments for building other JSON Schemas.
std::string SchemaNumber(const std::string& description);
std::string SchemaInteger(const std::string& description);
std::string SchemaString(const std::string& description);
std::string SchemaBool(const std::string& description);
std::string SchemaXyz(const std::string& title, const std::string& description);   // {x, y, z}
std::string SchemaArray(const std::string& items, const std::string& description);
// {"title": title, "description": ..., "type": "object", "properties": {properties}}, where
// `properties` is a comma-separated list of "\"name\": schema".
std::string SchemaObject(const std::string& title, const std::string& description, const std::string& properties);
std::string SchemaProperty(const std::string& name, const std::string& schema);   // "\"name\": schema"

}  // namespace alphred::record
