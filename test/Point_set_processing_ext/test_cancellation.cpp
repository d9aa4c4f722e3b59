// Cancellation through the callback: every long-running function, with either
// concurrency tag, cancelled part-way returns its documented cancelled result and leaves the
// input as it was: positions, normals and an unrelated property, bit for bit.
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

// A noisy cube with normals and an extra property, large enough that every function reports
// progress several times before it ends.
Point_set noisy_cube()
{
  auto cube = psx::generate_cube(24);
  psx::add_gaussian_noise(cube, 0.1, psx::Noise_direction::along_normal, 7);
  Point_set points;
  points.add_normal_map();
  auto tag = points.add_property_map<int>("tag", 0).first;
  for(std::size_t i = 0; i < cube.size(); ++i) {
    const auto it = points.insert(cube.points[i], cube.normals[i]);
    tag[*it] = int(i % 5);
  }
  return points;
}

struct Snapshot
{
  std::vector<Point> positions;
  std::vector<Vector> normals;
  std::vector<int> tags;

  explicit Snapshot(const Point_set& points)
  {
    const auto tag = points.property_map<int>("tag").first;
    for(auto it = points.begin(); it != points.end(); ++it) {
      positions.push_back(points.point(*it));
      normals.push_back(points.normal(*it));
      tags.push_back(tag[*it]);
    }
  }
  bool operator==(const Snapshot& other) const
  {
    return positions == other.positions && normals == other.normals && tags == other.tags;
  }
};

// Returns true until the reported fraction reaches `at`, false from then on; counts the calls
// (from any thread) and remembers whether it said no.
struct Canceller
{
  double at;
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<bool>> refused = std::make_shared<std::atomic<bool>>(false);

  std::function<bool(double)> callback() const
  {
    return [at = at, calls = calls, refused = refused](double fraction) {
      ++*calls;
      if(fraction >= at)
        *refused = true;
      return fraction < at;
    };
  }
};

template <typename Tag>
const char* tag_name()
{
  return std::is_same<Tag, CGAL::Parallel_tag>::value ? "Parallel_tag" : "Sequential_tag";
}

} // namespace

TEMPLATE_TEST_CASE("cancelling estimate_pca_normals leaves the normals untouched", "[cancellation][pca_normals]",
                   CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  const Snapshot before(points);
  const Canceller cancel{0.3};
  const bool done = psx::estimate_pca_normals<TestType>(
    points, 10, psx::parameters::normal_map(points.normal_map()).callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK_FALSE(done);
  CHECK(*cancel.refused);
  CHECK(Snapshot(points) == before);
}

TEMPLATE_TEST_CASE("cancelling orient_normals leaves the normals untouched", "[cancellation][orient_normals]",
                   CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  for(const double at : {0.2, 0.6, 0.85, 1.}) { // in the queries, the normals of the votes, the edges, at the end
    Point_set points = noisy_cube();
    for(std::size_t i = 0; i < points.size(); i += 3)
      points.normal(Point_set::Index(i)) = -points.normal(Point_set::Index(i));
    const Snapshot before(points);
    const Canceller cancel{at};
    const auto report = psx::orient_normals<TestType>(
      points, 10, psx::parameters::normal_map(points.normal_map()).callback(cancel.callback()));
    INFO(tag_name<TestType>() << ", cancelled at " << at);
    CHECK_FALSE(report.complete);
    CHECK(*cancel.refused);
    CHECK(Snapshot(points) == before);
  }
}

TEMPLATE_TEST_CASE("cancelling select_shape_aware_neighborhood_sizes returns an empty result",
                   "[cancellation][shape_aware]", CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  const Snapshot before(points);
  const Canceller cancel{0.3};
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<TestType>(
    points, psx::parameters::normal_map(points.normal_map()).callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK(*cancel.refused);
  CHECK(sizes.k_dim.empty());
  CHECK(sizes.e_dim.empty());
  CHECK(Snapshot(points) == before);
  // Not cancelled, the same call fills every point.
  const auto full = psx::select_shape_aware_neighborhood_sizes<TestType>(
    points, psx::parameters::normal_map(points.normal_map()).callback(Canceller{2.}.callback()));
  CHECK(full.k_dim.size() == points.size());
}

TEMPLATE_TEST_CASE("cancelling compute_directional_density_weights returns an empty result",
                   "[cancellation][density]", CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  const Snapshot before(points);
  const auto search = psx::make_kd_tree_search<TestType>(points);
  const Canceller cancel{0.3};
  const auto weights =
    psx::compute_directional_density_weights<TestType>(search, psx::parameters::callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK(*cancel.refused);
  CHECK(weights.weights.empty());
  CHECK(Snapshot(points) == before);
  const auto full = psx::compute_directional_density_weights<TestType>(search);
  CHECK(full.frames.size() == points.size());
}

TEMPLATE_TEST_CASE("cancelling mls_project_point_set leaves the points untouched", "[cancellation][mls]",
                   CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  const Snapshot before(points);
  const Canceller cancel{0.3};
  const psx::Mls_summary summary = psx::mls_project_point_set<TestType>(
    points, psx::parameters::normal_map(points.normal_map()).callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK(*cancel.refused);
  CHECK_FALSE(summary.completed);
  CHECK(Snapshot(points) == before);
}

TEMPLATE_TEST_CASE("cancelling compute_mls_feature_measures in either pass returns no measures",
                   "[cancellation][features]", CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  const Point_set points = noisy_cube();
  const Snapshot before(points);
  for(const double at : {0.2, 0.7}) { // the first pass reports [0, 0.5), the second [0.5, 1]
    const Canceller cancel{at};
    const psx::Mls_feature_measures measures =
      psx::compute_mls_feature_measures<TestType>(points, psx::parameters::callback(cancel.callback()));
    INFO(tag_name<TestType>() << ", cancelled at " << at);
    CHECK(*cancel.refused);
    CHECK_FALSE(measures.completed);
    CHECK(measures.normalized.distance.empty());
    CHECK(measures.raw.two_radii.empty());
  }
  CHECK(Snapshot(points) == before);
}

TEMPLATE_TEST_CASE("cancelling nvt_denoise_point_set leaves points, normals and the feature map untouched",
                   "[cancellation][nvt]", CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  auto feature = points.add_property_map<int>("feature", -7).first;
  const Snapshot before(points);
  const Canceller cancel{0.3};
  const psx::Nvt_denoising_summary summary = psx::nvt_denoise_point_set<TestType>(
    points, psx::parameters::normal_map(points.normal_map())
              .nvt_feature_map(feature)
              .number_of_iterations(5)
              .callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK(*cancel.refused);
  CHECK_FALSE(summary.completed);
  CHECK(Snapshot(points) == before);
  for(auto it = points.begin(); it != points.end(); ++it)
    REQUIRE(feature[*it] == -7);
}

TEMPLATE_TEST_CASE("cancelling vsa_segment_point_set keeps a consistent partition", "[cancellation][vsa]",
                   CGAL::Sequential_tag, CGAL::Parallel_tag)
{
  Point_set points = noisy_cube();
  auto proxy = points.add_property_map<int>("proxy", -1).first;
  const Snapshot before(points);
  // A callback that says no at its first call: the flood loop stops after its first flood.
  const Canceller cancel{0.};
  const psx::Vsa_segmentation segmentation = psx::vsa_segment_point_set<TestType>(
    points, psx::parameters::normal_map(points.normal_map()).vsa_proxy_map(proxy).callback(cancel.callback()));
  INFO(tag_name<TestType>());
  CHECK(*cancel.refused);
  CHECK(segmentation.stop == psx::Vsa_stop::cancelled);
  CHECK(Snapshot(points) == before);
  // The partition kept is consistent (each label a proxy or unassigned, every proxy holding
  // points, the counts adding up) and the output map holds it, -1 for unassigned.
  REQUIRE(segmentation.labels.size() == points.size());
  REQUIRE_FALSE(segmentation.proxies.empty());
  std::vector<std::size_t> held(segmentation.proxies.size(), 0);
  std::size_t i = 0, unassigned = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i) {
    const std::uint32_t label = segmentation.labels[i];
    if(label == psx::Vsa_segmentation::unassigned) {
      ++unassigned;
      REQUIRE(proxy[*it] == -1);
      continue;
    }
    REQUIRE(label < segmentation.proxies.size());
    REQUIRE(proxy[*it] == int(label));
    ++held[label];
  }
  CHECK(unassigned == segmentation.unassigned_points);
  for(std::size_t count : held)
    CHECK(count > 0);
}
