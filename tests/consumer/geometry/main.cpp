// Loads a mesh and samples colored points through the installed auvnet library.
#include <cstdio>
#include <exception>

#include "auvnet/geometry/import.h"
#include "auvnet/geometry/sample.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MESH\n");
    return 2;
  }
  try {
    const auto mesh = auvnet::geometry::load_mesh(argv[1]);
    const auto cloud = auvnet::geometry::sample_surface(mesh, 1000, 1);
    std::printf("%ld faces, %ld points, first at %f %f %f\n", static_cast<long>(mesh.F.rows()),
                static_cast<long>(cloud.size()), cloud.points(0, 0), cloud.points(0, 1), cloud.points(0, 2));
    return cloud.size() == 1000 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
