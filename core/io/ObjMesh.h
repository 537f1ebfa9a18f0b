#pragma once
// Triangle meshes from Wavefront OBJ files, for mesh colliders: `v x y z` vertices and `f`
// faces (v, v/vt, v//vn or v/vt/vn corners; negative indices count back from the last
// vertex; polygons are split into fans). Everything else (normals, texture coordinates,
// groups, materials) is skipped.
#include "physics/Types.h"
#include "util/Result.h"

#include <QString>

#include <array>
#include <vector>

namespace telar {

struct TriangleMesh {
    std::vector<physics::Vec3> vertices;
    std::vector<std::array<physics::Index, 3>> triangles;
    /// Edges shared by more than two triangles (0 for a manifold mesh). A collider made of
    /// the triangles as a thin shell does not need a manifold mesh; this is for the report.
    std::size_t nonManifoldEdges = 0;
    /// Edges of one triangle only (0 for a closed mesh).
    std::size_t boundaryEdges = 0;
    std::size_t degenerateTriangles = 0; ///< of zero area, dropped
};

/// Reads an OBJ file (at most 64 MiB). A failure names the file and the line: a vertex
/// that is not three finite numbers, a face with fewer than three corners or naming a vertex
/// not defined, a file with no faces (or only degenerate ones).
Result<TriangleMesh> readObjMesh(const QString& path);
/// The same from bytes (`name` in messages).
Result<TriangleMesh> parseObjMesh(const QByteArray& bytes, const QString& name);

} // namespace telar
