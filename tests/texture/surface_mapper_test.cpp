// The trained run applied to surfaces (SurfaceMapper) and the aligned mesh built from it
// (align_shape), on the tiny run: answers checked against the model called directly, through the
// trainer's own reading of the dataset, and against the masker and UV mapper at each face.
#include "auvnet/texture/surface_mapper.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/untangle.h"
#include "auvnet/learn/io/trained_model.h"
#include "auvnet/learn/io/training_set_file.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/error.h"
#include "tiny_preset.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace learn = auvnet::learn;

namespace auvnet::texture {
namespace {

// A [n, k] float tensor as a double matrix.
Eigen::MatrixXd to_matrix(const torch::Tensor& t) {
  const torch::Tensor d = t.to(torch::kFloat64).contiguous();
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(d.data_ptr<double>(), d.size(0),
                                                                                                 d.size(1));
}

struct TinyShape {
  test::ScratchDir dir;
  fs::path run;
  geo::ShapeRecord record;  // the "long" box of the run's dataset
  Eigen::MatrixXd points, normals;
};

// One fit per test process, shared by the tests of this file.
const TinyShape& tiny_shape() {
  static const TinyShape* shape = [] {
    auto* made = new TinyShape;
    made->run = test::fit_tiny_run(made->dir);
    made->record = geo::read_shape(geo::shape_file(made->dir / "data", "long"));
    made->points = made->record.cloud.points.cast<double>();
    made->normals = made->record.cloud.normals.cast<double>();
    return made;
  }();
  return *shape;
}

TEST(SurfaceMapper, GivesWhatTheModelGivesOnTheTrainersTensorsAndTheSameAnswerForTheSamePoint) {
  const TinyShape& tiny = tiny_shape();
  const SurfaceMapper mapper(tiny.run);
  EXPECT_EQ(mapper.charts(), 2);  // the tiny preset's two generators
  EXPECT_EQ(fs::canonical(mapper.dataset()), fs::canonical(tiny.dir / "data"));
  const SurfaceMaps maps = mapper.map(tiny.record.voxels, tiny.points, tiny.normals);
  ASSERT_EQ(maps.uv.rows(), tiny.points.rows());
  ASSERT_EQ(maps.masks.rows(), tiny.points.rows());
  ASSERT_EQ(maps.masks.cols(), 2);

  // The model called on the tensors the trainer reads from the dataset (its own voxel layout,
  // [5, R, R, R]): the mapper must feed it the same grid and points.
  learn::TrainedModel trained = learn::load_trained_model(tiny.run);  // forward() is not const
  const learn::TrainingShape shape = learn::to_training_shape(tiny.record);
  torch::NoGradGuard no_grad;
  const learn::ShapeCode code = trained.model->encode(shape.voxels);
  const Eigen::MatrixXd uv = to_matrix(trained.model->uv_mapper->forward(shape.points, code.z));
  const Eigen::MatrixXd masks = to_matrix(trained.model->masker->forward(shape.points, shape.normals, code.z));
  // Both are float computations of one network on one input: they differ by rounding at most.
  EXPECT_LT((maps.uv - uv).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((maps.masks.cast<double>() - masks).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_GT((uv.rowwise() - uv.colwise().mean()).cwiseAbs().maxCoeff(), 1e-3);  // a map, not a constant
  EXPECT_LT((maps.masks.rowwise().sum().array() - 1).abs().maxCoeff(), 1e-5);

  // The same points again, or as the first of many (past the mapper's blocks of 65536 rows), or
  // asked only for the UVs or only for the masks: the same answers.
  const SurfaceMaps again = mapper.map(tiny.record.voxels, tiny.points, tiny.normals);
  EXPECT_EQ(again.uv, maps.uv);
  EXPECT_EQ(again.masks, maps.masks);
  const Eigen::Index copies = 65536 / tiny.points.rows() + 2, n = tiny.points.rows();
  const SurfaceMaps many = mapper.map(tiny.record.voxels, tiny.points.replicate(copies, 1), tiny.normals.replicate(copies, 1));
  for (Eigen::Index copy = 0; copy < copies; ++copy) {
    EXPECT_LT((many.uv.middleRows(copy * n, n) - maps.uv).cwiseAbs().maxCoeff(), 1e-6) << "copy " << copy;
    EXPECT_LT((many.masks.middleRows(copy * n, n) - maps.masks).cwiseAbs().maxCoeff(), 1e-6) << "copy " << copy;
  }
  const SurfaceMaps uv_only = mapper.map(tiny.record.voxels, tiny.points, tiny.normals, Wanted::uv);
  EXPECT_EQ(uv_only.uv, maps.uv);
  EXPECT_EQ(uv_only.masks.rows(), 0);
  const SurfaceMaps masks_only = mapper.map(tiny.record.voxels, tiny.points, tiny.normals, Wanted::masks);
  EXPECT_EQ(masks_only.masks, maps.masks);
  EXPECT_EQ(masks_only.uv.rows(), 0);
  // Another shape's grid is another code: other answers for the same points.
  const geo::ShapeRecord tall = geo::read_shape(geo::shape_file(tiny.dir / "data", "tall"));
  EXPECT_GT((mapper.map(tall.voxels, tiny.points, tiny.normals, Wanted::uv).uv - maps.uv).cwiseAbs().maxCoeff(), 1e-4);

  geo::VoxelGrid coarse;
  coarse.resolution = 8;
  coarse.values.assign(8 * 8 * 8 * 5, 0.0f);
  EXPECT_THROW(mapper.map(coarse, tiny.points, tiny.normals), TextureError);
}

// With the raw learned UVs, each face is in the chart of the masker's largest mask at its centre
// and each corner at the UV mapper's value at its vertex, in that chart's frame; the fold-free
// charts keep the faces' charts and leave no face flipped or collapsed. Either way the same mesh
// gives the same mesh again, whatever the number of threads.
TEST(AlignShape, PutsEachFaceInTheMaskersChartAtTheUvMappersCoordinates) {
  const TinyShape& tiny = tiny_shape();
  const SurfaceMapper mapper(tiny.run);
  const ChartFrames frames = run_chart_frames(mapper, tiny.run);
  const geo::Mesh mesh = geo::load_shape_mesh(tiny.record, {});
  TextureOptions options;
  options.size = 32;
  options.fold_free = false;
  const AlignedShape raw = align_shape(mapper, frames, tiny.record.voxels, mesh, options);

  const Eigen::Index faces = mesh.F.rows();
  Eigen::MatrixXd centres(faces, 3), normals(faces, 3);
  for (Eigen::Index f = 0; f < faces; ++f) {
    centres.row(f) = (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0;
    normals.row(f) = geo::surface_normal(mesh, f, Eigen::Vector3d::Constant(1.0 / 3), geo::face_normal(mesh, f)).transpose();
  }
  const Eigen::VectorXi chart = chart_of(mapper.map(tiny.record.voxels, centres, normals, Wanted::masks).masks);
  const Eigen::MatrixXd vertex_uv = mapper.map(tiny.record.voxels, mesh.V, mesh.V, Wanted::uv).uv;
  ASSERT_EQ(raw.mesh.F, mesh.F);
  EXPECT_EQ(raw.mesh.V, mesh.V);
  EXPECT_EQ(raw.mesh.FM, chart);
  for (Eigen::Index f = 0; f < faces; ++f)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2d wanted = frames.to_texture(chart[f], vertex_uv.row(mesh.F(f, c)).transpose());
      EXPECT_LT((raw.mesh.UV.row(raw.mesh.FUV(f, c)).transpose() - wanted).norm(), 1e-12) << "face " << f << " corner " << c;
    }
  ASSERT_EQ(raw.charts.size(), 2u);
  ASSERT_EQ(raw.mesh.materials.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(raw.charts[k].rgba.size(), cv::Size(32, 32));
    EXPECT_EQ(raw.mesh.materials[k].texture_path, chart_image_name(k));
    // Every texel that shows a face shows one of the chart's own.
    for (auto texel = raw.charts[k].face.begin<int>(); texel != raw.charts[k].face.end<int>(); ++texel)
      if (*texel >= 0) ASSERT_EQ(chart[*texel], k) << "chart " << k << " shows face " << *texel;
  }

  options.fold_free = true;
  options.threads = 1;
  const AlignedShape untangled = align_shape(mapper, frames, tiny.record.voxels, mesh, options);
  EXPECT_EQ(untangled.mesh.FM, chart);
  // Positive: counter-clockwise, as the faces are seen from outside.
  EXPECT_GT(geo::signed_uv_areas(untangled.mesh.UV, untangled.mesh.FUV).minCoeff(), 0.0);
  options.threads = 2;
  const AlignedShape again = align_shape(mapper, frames, tiny.record.voxels, mesh, options);
  EXPECT_EQ(again.mesh.UV, untangled.mesh.UV);
  EXPECT_EQ(again.mesh.FUV, untangled.mesh.FUV);
}

}  // namespace
}  // namespace auvnet::texture
