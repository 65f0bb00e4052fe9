// Per-vertex tangent frames for normal maps, computed from a mesh's uvs where the file has none.
#pragma once

#include "kdtrace/scene.h"

namespace kdtrace {

/// Fills mesh.tangents (Mesh's convention) from positions, normals and uvs, in the manner of
/// MikkTSpace (Mikkelsen, "Simulation of Wrinkled Surfaces Revisited", 2008): each triangle's
/// dP/du and dP/dv are projected into the vertex normal's plane, normalised and weighted by the
/// corner's angle; w is the sign that turns cross(normal, tangent) towards the summed dP/dv. Unlike
/// MikkTSpace, vertices are never split (a mirrored uv seam that shares vertices averages). Where
/// uv gives no direction (no uvs, zero-area uv triangles) the tangent is any unit vector
/// perpendicular to the normal. Needs one normal per position.
void computeTangents(Mesh& mesh);

/// computeTangents for every mesh whose material has a normal map and whose file gave no tangents.
void addMissingTangents(Scene& scene);

}  // namespace kdtrace
