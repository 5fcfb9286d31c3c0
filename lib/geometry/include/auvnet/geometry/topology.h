#pragma once
// Combinatorial checks of a triangle mesh: closed, 2-manifold, connected components.
#include <Eigen/Core>

namespace auvnet::geometry {

struct Topology {
  int boundary_edges = 0;        // edges with one face
  int non_manifold_edges = 0;    // edges with three or more faces
  int misoriented_edges = 0;     // edges whose two faces run along them in the same direction
  int non_manifold_vertices = 0; // vertices whose faces form more than one fan
  int components = 0;            // connected components (through shared vertices)

  // Every edge has exactly two faces, oriented consistently.
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0; }
  // Every edge has at most two faces and every vertex one fan of faces.
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
};

// The topology of the triangles F.
//   F             #F by 3 triangle indices
//   vertex_count  #V, greater than every index in F
Topology mesh_topology(const Eigen::MatrixXi& F, Eigen::Index vertex_count);

}  // namespace auvnet::geometry
