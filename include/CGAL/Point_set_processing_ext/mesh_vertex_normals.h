// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_MESH_VERTEX_NORMALS_H
#define CGAL_POINT_SET_PROCESSING_EXT_MESH_VERTEX_NORMALS_H

/// \file mesh_vertex_normals.h
/// Vertex normals of a mesh as the plain mean of the incident face normals: the normals the
/// thesis's experiments (Tables B.1-B.4) take for mesh models.

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtNormals
/// Computes, for every vertex of `mesh` in `vertices(mesh)` order, the normalized sum of the
/// unit normals of its incident faces (each face counts once, whatever its area or angle).
///
/// Unlike `CGAL::Polygon_mesh_processing::compute_vertex_normals()`, which weighs faces by their
/// angles at the vertex, this is the unweighted mean the thesis uses. A vertex without incident
/// face, or whose face normals cancel, gets the zero vector (a degenerate result, not an error).
///
/// \tparam PolygonMesh a model of `FaceListGraph`, e.g. `CGAL::Surface_mesh`
/// \returns one normal per vertex, of the mesh's kernel `Vector_3` type.
/// Complexity: linear in the size of the mesh.
template <typename PolygonMesh>
auto compute_mean_face_normals_at_vertices(const PolygonMesh& mesh)
{
  using Vertex_point_map = typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type;
  using Kernel = typename CGAL::Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel;
  using Vector_3 = typename Kernel::Vector_3;
  std::vector<Vector_3> normals;
  normals.reserve(num_vertices(mesh));
  for(auto v : vertices(mesh)) {
    Vector_3 sum = CGAL::NULL_VECTOR;
    if(halfedge(v, mesh) != boost::graph_traits<PolygonMesh>::null_halfedge())
      for(auto f : CGAL::faces_around_target(halfedge(v, mesh), mesh))
        if(f != boost::graph_traits<PolygonMesh>::null_face())
          sum = sum + CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh);
    const double length = std::sqrt(CGAL::to_double(sum.squared_length()));
    normals.push_back(length > 0. ? sum / length : CGAL::NULL_VECTOR);
  }
  return normals;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_MESH_VERTEX_NORMALS_H
