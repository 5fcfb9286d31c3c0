#pragma once
// Prior targets of the prior loss (paper Sec. 3.2, supplementary Sec. 2): per point, the target
// chart mask(s) and the target UV that initialise the UV mapper and the masker. One named prior
// per dataset, all registered in one table (prior.cpp), so a preset names its prior by string.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

using MaskMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using UvMatrix = Eigen::Matrix<float, Eigen::Dynamic, 2, Eigen::RowMajor>;

struct PriorTargets {
  MaskMatrix masks;  // #P by charts, each entry 0 or 1, each row sums to 1
  UvMatrix uv;       // #P by 2 target UV coordinates
  // How the rule had to be read on this shape where the paper's reading finds nothing (a chair
  // whose seat column is empty: the column widened); empty when it applied as written.
  std::string note;
};

struct Prior {
  std::string name;         // registry key, e.g. "shapenet-cars"
  int charts = 2;           // number of chart masks (basis generators): 2, or 4 for chairs
  std::string uv_target;    // which UV target applies, e.g. "(x, z)"
  std::string description;  // the mask rule in one line
  // The rule on input that targets_at has checked.
  PriorTargets (*rule)(const PointCloud& shape_points, const PointCloud& at, const std::string& shape) = nullptr;

  // The targets at the points `at` of one shape, in the dataset's normalised frame, with the
  // quantities the rule takes from the whole shape (its box, a chair's seat height and top)
  // measured on `shape_points`, so that any points of a shape (a mesh's face centres) get the
  // prior that its stored points were trained with. Throws GeometryError naming `shape` unless
  // both clouds have one normal per point and every position and normal is finite.
  PriorTargets targets_at(const PointCloud& shape_points, const PointCloud& at, const std::string& shape) const;

  // The targets of a shape's own points: targets_at(cloud, cloud, shape).
  PriorTargets compute(const PointCloud& cloud, const std::string& shape) const { return targets_at(cloud, cloud, shape); }
};

// Every registered prior, in a fixed order.
const std::vector<Prior>& prior_table();

// The prior called `name`; throws GeometryError listing the known names when there is none.
const Prior& find_prior(const std::string& name);

}  // namespace auvnet::geometry
