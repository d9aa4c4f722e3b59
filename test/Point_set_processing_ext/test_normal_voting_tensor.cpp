// Stage 1 of the ch. 8 denoising at one point: NVT (8.1), BEO and the update (8.6)/(8.7) on
// configurations with known answers (Fig. 8.3 and its corner and plane analogues).
#include <CGAL/Point_set_processing_ext/internal/normal_voting_tensor.h>

#include <catch2/catch.hpp>

#include <array>

#include <cmath>
#include <random>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using psx::internal::Vec3;

namespace {
double angle(const Vec3& a, const Vec3& b) { return std::acos(std::min(1., psx::internal::dot3(a, b))); }
psx::internal::Nvt_update update(const Vec3& n, const std::vector<Vec3>& neighbors, double rho, double tau = 0.1)
{
  return psx::internal::nvt_normal_update(n, neighbors.size(), [&](std::size_t j) { return neighbors[j]; },
                                          psx::internal::Binary_vote{rho}, tau, 3.);
}
} // namespace

TEST_CASE("NVT/BEO keeps the normals of a perfect dihedral edge (Fig. 8.3)", "[nvt]")
{
  // Faces whose normals are 60 degrees apart; a point of face A on the edge sees 8 neighbors on
  // each face.
  const Vec3 a{0., 0., 1.}, b{std::sin(M_PI / 3.), 0., std::cos(M_PI / 3.)};
  std::vector<Vec3> neighbors(8, a);
  neighbors.insert(neighbors.end(), 8, b);
  SECTION("rho above cos 60: face B is cut off, the neighborhood is flat")
  {
    const auto r = update(a, neighbors, 0.9);
    CHECK(r.nb_voters == 8);
    CHECK(r.kind == psx::Feature_label::face);
    CHECK(angle(r.normal, a) < 1e-12);
  }
  SECTION("rho below cos 60: both faces vote, the tensor is an edge, and n stays")
  {
    const auto r = update(a, neighbors, 0.);
    CHECK(r.nb_voters == 16);
    CHECK(r.kind == psx::Feature_label::edge);
    CHECK(r.eigenvalues[2] < 1e-12); // nothing along the edge direction
    CHECK(angle(r.normal, a) < 1e-12);
    // Without the binary eigenvalues, T n itself would pull n towards face B.
    double tn[3] = {0., 0., 0.};
    for(const Vec3& m : neighbors)
      for(int c = 0; c < 3; ++c)
        tn[c] += psx::internal::dot3(m, a) * m[c] / 16.;
    CHECK(angle(psx::internal::normalized3({3. * a[0] + tn[0], 3. * a[1] + tn[1], 3. * a[2] + tn[2]}), a) > 0.05);
  }
  const auto sums_to_one = update(a, neighbors, 0.).eigenvalues;
  CHECK(sums_to_one[0] + sums_to_one[1] + sums_to_one[2] == Approx(1.).epsilon(1e-14));
}

TEST_CASE("NVT/BEO at a cube corner keeps the normal, on a noisy plane it pulls it in", "[nvt]")
{
  const Vec3 x{1., 0., 0.}, y{0., 1., 0.}, z{0., 0., 1.};
  std::vector<Vec3> corner{x, x, x, y, y, y, z, z, z};
  const Vec3 tilted = psx::internal::normalized3({1., 1., 1.});
  const auto at_corner = update(tilted, corner, -1.);
  CHECK(at_corner.kind == psx::Feature_label::corner);
  CHECK(angle(at_corner.normal, tilted) < 1e-12); // T~ = I

  std::mt19937 random(5);
  std::normal_distribution<double> noise(0., 0.05);
  std::vector<Vec3> plane;
  for(int j = 0; j < 20; ++j)
    plane.push_back(psx::internal::normalized3({noise(random), noise(random), 1.}));
  const Vec3 n = psx::internal::normalized3({std::tan(10. * M_PI / 180.), 0., 1.});
  const auto smoothed = update(n, plane, 0.9);
  CHECK(smoothed.kind == psx::Feature_label::face);
  INFO("angle to z: " << angle(n, z) << " before, " << angle(smoothed.normal, z) << " after");
  CHECK(angle(smoothed.normal, z) < 0.8 * angle(n, z)); // D = 3: about 3/4 of the angle per step
  // No voter (all neighbors beyond rho): the normal is kept.
  const auto alone = update(x, plane, 0.5);
  CHECK(alone.nb_voters == 0);
  CHECK(angle(alone.normal, x) == 0.);
}

TEST_CASE("The shape-aware votes of §1.5.1 weigh the tensor (1.13), and b = inf is the cut-off", "[nvt]")
{
  // a = 0.9, b = 1: (1.13) rises from the cosine 2a - 1 = 0.8 to 1 at the cosine 1 and weighs
  // the cosine 0.9 (x = 0.95, the middle of [a, a']) by one half.
  const Vec3 a{0., 0., 1.}, c{std::sqrt(1. - 0.81), 0., 0.9};
  std::vector<Vec3> neighbors(8, a);
  neighbors.insert(neighbors.end(), 8, c);
  const auto soft = psx::internal::nvt_normal_update(a, neighbors.size(), [&](std::size_t j) { return neighbors[j]; },
                                                     psx::internal::Sigmoid_vote{0.9, 1.}, 0.1, 3.);
  // T = (8 a a^T + 4 c c^T) / 12: eigenvalues 1/2 +- sqrt(1/4 - (2/3)(1/3) sin^2), sin^2 = 0.19.
  const double root = std::sqrt(0.25 - 2. / 9. * 0.19);
  CHECK(soft.nb_voters == 16);
  CHECK(soft.eigenvalues[0] == Approx(0.5 + root).epsilon(1e-12));
  CHECK(soft.eigenvalues[1] == Approx(0.5 - root).epsilon(1e-12));
  CHECK(std::abs(soft.eigenvalues[2]) < 1e-12);
  // The cut-off at rho is the sigmoid with a = (1 + rho)/2 and b = inf: the same update.
  for(double rho : {0.5, 0.95}) {
    const auto hard = update(a, neighbors, rho);
    const auto sharp = psx::internal::nvt_normal_update(a, neighbors.size(), [&](std::size_t j) { return neighbors[j]; },
                                                        psx::internal::Sigmoid_vote{(1. + rho) / 2., HUGE_VAL}, 0.1, 3.);
    CHECK(sharp.nb_voters == hard.nb_voters);
    CHECK(angle(sharp.normal, hard.normal) < 1e-15);
  }
}

TEST_CASE("The automatic tau is the log-middle of the noise eigenvalue and the smallest dominant one", "[nvt]")
{
  // Three tensors: the 99th percentile of lambda2 of three values is the middle one (0.04), the
  // smallest lambda1 0.8: tau = sqrt(0.04 * 0.8).
  const std::vector<std::array<double, 3>> three{{0.9, 0.09, 0.01}, {0.95, 0.04, 0.01}, {0.8, 0.01, 0.}};
  CHECK(psx::internal::automatic_tau(three, 0.3) == Approx(std::sqrt(0.04 * 0.8)).epsilon(1e-14));
  CHECK(psx::internal::automatic_tau({}, 0.3) == 0.3); // no tensor: the fallback
  // Noise-free (lambda2 = 0 everywhere): half the smallest dominant eigenvalue.
  CHECK(psx::internal::automatic_tau({{1., 0., 0.}, {0.9, 0., 0.}}, 0.3) == Approx(0.45));
}

TEST_CASE("The automatic rho is the cosine of 1.6 median neighbor-normal angles", "[nvt]")
{
  const double degree = M_PI / 180.;
  CHECK(psx::internal::automatic_rho(10. * degree) == Approx(std::cos(16. * degree)).epsilon(1e-14));
  CHECK(psx::internal::automatic_rho(0.) == Approx(std::cos(degree)).epsilon(1e-14)); // at least 1 degree
  CHECK(psx::internal::automatic_rho(80. * degree) == Approx(0.).margin(1e-15));      // at most 90 degrees
  // Three pairs at 10, 20 and 30 degrees: the median is 20 (to half a 0.01-degree bin).
  const std::vector<Vec3> normals{{0., 0., 1.}, {std::sin(10. * degree), 0., std::cos(10. * degree)},
                                  {std::sin(20. * degree), 0., std::cos(20. * degree)},
                                  {std::sin(30. * degree), 0., std::cos(30. * degree)}};
  const std::vector<std::vector<std::size_t>> neighbors{{1, 2, 3}, {}, {}, {}};
  const double median = psx::internal::median_neighbor_normal_angle(
    normals.size(), [&](std::size_t i) { return neighbors[i].size(); }, [&](std::size_t i) { return normals[i]; },
    [&](std::size_t i, std::size_t j) { return normals[neighbors[i][j]]; });
  CHECK(median / degree == Approx(20.).margin(0.006));
  CHECK(psx::internal::median_neighbor_normal_angle(
          1, [](std::size_t) { return std::size_t(0); }, [&](std::size_t) { return normals[0]; },
          [&](std::size_t, std::size_t) { return normals[0]; }) == 0.); // no pair
}

// Stage 3 kernels: the restricted quadric updates of §8.2.3 on exact configurations.
#include <CGAL/Point_set_processing_ext/internal/restricted_quadric_updates.h>

namespace {
// Samples of the three faces x = 0, y = 0, z = 0 of the octant x, y, z >= 0 near the origin, with
// their exact normals, seen as offsets from `from`; `faces` selects which faces take part.
void corner_samples(const Vec3& from, int faces, std::vector<Vec3>& offsets, std::vector<Vec3>& normals)
{
  for(int axis = 0; axis < faces; ++axis)
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j) {
        Vec3 p{0., 0., 0.}, n{0., 0., 0.};
        p[(axis + 1) % 3] = 0.1 * i;
        p[(axis + 2) % 3] = 0.1 * j;
        n[axis] = -1.;
        offsets.push_back({p[0] - from[0], p[1] - from[1], p[2] - from[2]});
        normals.push_back(n);
      }
}
} // namespace

TEST_CASE("Restricted quadric updates: corners, edges and flats go where the planes say", "[nvt]")
{
  namespace in = psx::internal;
  const Vec3 from{0.03, -0.02, 0.04}; // a noisy copy of the corner at the origin
  std::vector<Vec3> offsets, normals;
  corner_samples(from, 3, offsets, normals);
  const auto offset_at = [&](std::size_t j) { return offsets[j]; };
  const auto normal_at = [&](std::size_t j) { return normals[j]; };
  // (8.11): the three planes meet at the origin, -from away.
  const auto corner = in::corner_target(offsets.size(), offset_at, normal_at);
  REQUIRE(corner);
  CHECK(std::hypot((*corner)[0] + from[0], (*corner)[1] + from[1], (*corner)[2] + from[2]) < 1e-12);
  // (8.12): the move is taken within ν of the original position and refused beyond it.
  CHECK(in::bounded_move(corner, {0., 0., 0.}, 0.1)[0] == (*corner)[0]);
  CHECK(in::bounded_move(corner, {0., 0., 0.}, 0.01)[0] == 0.);
  CHECK(in::bounded_move(std::nullopt, {0., 0., 0.}, 1.)[2] == 0.);

  // (8.13): two faces (x = 0 and y = 0) meet along the z axis; the point moves onto the axis
  // and keeps its height z.
  offsets.clear();
  normals.clear();
  corner_samples(from, 2, offsets, normals);
  const auto edge = in::edge_target({0., 0., 1.}, offsets.size(), offset_at, normal_at);
  REQUIRE(edge);
  CHECK(std::abs((*edge)[0] + from[0]) < 1e-12);
  CHECK(std::abs((*edge)[1] + from[1]) < 1e-12);
  CHECK(std::abs((*edge)[2]) < 1e-12);
  // One face alone cannot pin a corner down.
  offsets.clear();
  normals.clear();
  corner_samples(from, 1, offsets, normals);
  CHECK_FALSE(in::corner_target(offsets.size(), offset_at, normal_at));

  // (8.16): on the plane x = 0 with equal normals, the point moves α of its height back.
  const Vec3 n{-1., 0., 0.};
  const Vec3 move = in::flat_move(n, offsets.size(), offset_at, normal_at, 0.1, 0.2);
  CHECK(move[0] == Approx(-0.1 * from[0]).epsilon(1e-12));
  CHECK(move[1] == 0.);
  CHECK(move[2] == 0.);
  CHECK(in::flat_move(n, 0, offset_at, normal_at, 0.1, 0.2)[0] == 0.);

  // The bandwidths of (8.17): two neighbors at heights 0.1 and 0.3 above p_i, one with p_i's
  // normal, one tilted. Without bandwidths both weigh 1; with the normal bandwidth the tilted
  // one weighs exp(-16 |dn|^2 / delta^2).
  const Vec3 up{0., 0., 1.}, tilted = in::normalized3({0.1, 0., 1.});
  const std::vector<Vec3> two_offsets{{0., 0., 0.1}, {0., 0., 0.3}}, two_normals{up, tilted};
  const auto two_offset_at = [&](std::size_t j) { return two_offsets[j]; };
  const auto two_normal_at = [&](std::size_t j) { return two_normals[j]; };
  const double h_tilted = in::dot3(tilted, two_offsets[1]);
  const Vec3 plain = in::flat_move(up, 2, two_offset_at, two_normal_at, 1., 0.5, in::Flat_update_bandwidths{0., 0.});
  CHECK(plain[2] == Approx((0.1 + h_tilted) / 2.).epsilon(1e-12));
  const Vec3 dn{up[0] - tilted[0], up[1] - tilted[1], up[2] - tilted[2]};
  const double w = std::exp(-16. * in::dot3(dn, dn) / 0.25);
  const Vec3 weighted = in::flat_move(up, 2, two_offset_at, two_normal_at, 1., 0.5, in::Flat_update_bandwidths{16., 0.});
  CHECK(weighted[2] == Approx((0.1 + w * h_tilted) / (1. + w)).epsilon(1e-12));
}

// Stage 2: the classification of §8.2.2 on a clean cube with its exact (edge-blended) normals.
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

TEST_CASE("Stage 2 classifies a clean cube's points as its labels say", "[nvt]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto cube = psx::generate_cube(21); // spacing 0.05
  const psx::Kd_tree_search<Kernel> search(cube.points);
  const double epsilon = 2. * 0.05; // ε = 2 ℓ (§8.3.1)
  std::vector<Vec3> normals;
  for(const auto& n : cube.normals)
    normals.push_back({n.x(), n.y(), n.z()});
  std::size_t wrong = 0;
  std::vector<psx::Neighbor> neighbors;
  for(std::size_t i = 0; i < cube.size(); ++i) {
    search.within_radius(i, epsilon * (1. + 1e-9), neighbors);
    const auto c = psx::internal::classify_point(
      normals[i], neighbors.size(), [&](std::size_t j) { return psx::internal::offset(search, i, neighbors[j].index); },
      [&](std::size_t j) { return normals[neighbors[j].index]; }, 0.9, 0.05, epsilon);
    const auto expected = cube.labels[i] == psx::Feature_label::face   ? psx::Feature_label::face
                          : cube.labels[i] == psx::Feature_label::edge ? psx::Feature_label::edge
                                                                       : psx::Feature_label::corner;
    wrong += c.kind != expected;
    if(cube.labels[i] == psx::Feature_label::edge) {
      // The edge direction is one of the axes.
      const double largest = std::max({std::abs(c.edge_direction[0]), std::abs(c.edge_direction[1]),
                                       std::abs(c.edge_direction[2])});
      CHECK(largest == Approx(1.).epsilon(1e-9));
    }
  }
  CHECK(wrong == 0);
}

TEST_CASE("With the cut-off rho, lambda2 <= 1 - rho^2: the BEO's edge branch needs tau <= 1 - rho^2", "[nvt]")
{
  // Voters within arccos ρ of n: λ1 >= <n, T n> >= ρ², so λ2 + λ3 <= 1 - ρ². Random voters of
  // every spread, for three ρ: the bound holds. Voters on the cone's rim reach it, and show
  // where each branch can fire.
  std::mt19937 random(3);
  std::normal_distribution<double> gauss(0., 1.);
  const Vec3 n{0., 0., 1.};
  for(double rho : {0.5, 0.8, 0.95}) {
    double largest_second = 0.;
    for(int trial = 0; trial < 2000; ++trial) {
      std::vector<Vec3> voters;
      const double spread = 0.05 + 2. * double(trial % 20) / 20.;
      while(voters.size() < 16) {
        const Vec3 v = psx::internal::normalized3({spread * gauss(random), spread * gauss(random), 1.});
        if(psx::internal::dot3(v, n) >= rho)
          voters.push_back(v);
      }
      const auto r = update(n, voters, rho);
      REQUIRE(r.eigenvalues[1] + r.eigenvalues[2] <= 1. - rho * rho + 1e-12);
      largest_second = std::max(largest_second, r.eigenvalues[1]);
    }
    INFO("rho " << rho << ": largest lambda2 of random voters " << largest_second << ", bound " << 1. - rho * rho);
    if(rho * rho < 1. / 3.)
      continue; // below, a ring on the rim has λ3 = ρ², not (1 - ρ²)/2
    // A ring of voters on the rim of the cone: λ2 = λ3 = (1 - ρ²)/2, the corner branch's bound.
    const double s = std::sqrt(1. - rho * rho);
    std::vector<Vec3> rim;
    for(int j = 0; j < 16; ++j)
      rim.push_back({s * std::cos(2. * M_PI * j / 16.), s * std::sin(2. * M_PI * j / 16.), rho});
    const auto ring = update(n, rim, rho - 1e-12, 0.5 * (1. - rho * rho) - 1e-9);
    CHECK(ring.eigenvalues[2] == Approx(0.5 * (1. - rho * rho)).epsilon(1e-9));
    CHECK(ring.kind == psx::Feature_label::corner); // τ just below (1 - ρ²)/2: the corner branch fires
    // Two groups on opposite sides of the rim: λ2 = 1 - ρ², the edge branch's bound. With τ = 0.3
    // it fires for ρ = 0.8 (1 - ρ² = 0.36), never for ρ = 0.95 (0.0975).
    const std::vector<Vec3> pair(8, Vec3{s, 0., rho}), other(8, Vec3{-s, 0., rho});
    std::vector<Vec3> two = pair;
    two.insert(two.end(), other.begin(), other.end());
    const auto split = update(n, two, rho - 1e-12, 0.3);
    CHECK(split.eigenvalues[1] == Approx(1. - rho * rho).epsilon(1e-9));
    CHECK(split.kind == (1. - rho * rho >= 0.3 ? psx::Feature_label::edge : psx::Feature_label::face));
  }
}

TEST_CASE("Stage 2 by tangent planes: a point on an edge, on a corner, beside an edge, on a face", "[nvt]")
{
  // Two faces z = 0 (normal z) and x = 0 (normal x) meeting on the y axis, and a third y = 0 for
  // the corner; neighbors on a grid of spacing 1, normals exact, band 0.3, τ = 0.3.
  std::vector<Vec3> offsets, normals;
  const auto classify = [&](const Vec3& at) {
    std::vector<Vec3> relative;
    for(const Vec3& p : offsets)
      relative.push_back({p[0] - at[0], p[1] - at[1], p[2] - at[2]});
    std::vector<std::size_t> voters;
    // The point's own normal: that of the first face it lies on.
    const Vec3 own = at[2] == 0. ? Vec3{0., 0., 1.} : at[0] == 0. ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
    return psx::internal::classify_by_tangent_planes(
      own, relative.size(), [&](std::size_t j) { return relative[j]; }, [&](std::size_t j) { return normals[j]; }, 0.3,
      0.3, voters);
  };
  for(int a = 1; a <= 3; ++a)
    for(int b = 0; b <= 3; ++b) {
      offsets.push_back({double(a), double(b), 0.}); // z = 0, x > 0
      normals.push_back({0., 0., 1.});
      offsets.push_back({0., double(b), double(a)}); // x = 0, z > 0
      normals.push_back({1., 0., 0.});
    }
  const auto on_edge = classify({0., 1., 0.});
  CHECK(on_edge.kind == psx::Feature_label::edge);
  CHECK(std::abs(on_edge.edge_direction[1]) == Approx(1.).epsilon(1e-9)); // along y
  CHECK(classify({1., 1., 0.}).kind == psx::Feature_label::face); // a spacing beside the edge: only z = 0 passes
  CHECK(classify({2., 2., 0.}).kind == psx::Feature_label::face);
  for(int a = 1; a <= 3; ++a)
    for(int b = 0; b <= 3; ++b) {
      offsets.push_back({double(a), 0., double(b)}); // y = 0
      normals.push_back({0., 1., 0.});
    }
  CHECK(classify({0., 0., 0.}).kind == psx::Feature_label::corner); // 13, 12 and 12 voters of the three faces
}
