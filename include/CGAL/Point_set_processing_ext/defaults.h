// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_DEFAULTS_H
#define CGAL_POINT_SET_PROCESSING_EXT_DEFAULTS_H

/// \file defaults.h
/// The default value of every numeric parameter of the package, written once. The algorithms,
/// the `psx` command line, the benchmarks and the manual read them from here. Defaults of an
/// enumeration type (`defaults::density_weight`, `defaults::vsa_split_rule`, ...) are in the
/// same namespace, next to their enumeration in the family's header.

#include <array>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtRef
/// The package's defaults, one `constexpr` each, named as the parameter they fill in.
namespace defaults {

// --- the neighborhood layer (ch. 1.1, ch. 2) -----------------------------------------------------

/// Points per k-d tree leaf. CGAL's default; the ch. 2 study (benchmark/kd_tree_query_cost)
/// measures 4..10 as the fastest range for k = 8..16 on surface samples.
constexpr unsigned int bucket_size = 10;
/// ε_m of (1.7), (1.8), (6.1): neighbors closer than this are dropped (they make directions and
/// distance quotients numerically meaningless). The thesis says "machine accuracy".
constexpr double machine_epsilon = std::numeric_limits<double>::epsilon();
/// ε_r of (1.7), (1.8): (6.1) relaxes by ε_m as well, so the default is the same value.
constexpr double relaxation_epsilon = machine_epsilon;

// --- normals ---------------------------------------------------------------------------------------

/// k of the PCA normals (then oriented by `orient_normals()`) estimated where an algorithm or
/// `psx` needs normals and the input has none; CGAL's examples of `pca_estimate_normals` use the
/// same 16.
constexpr unsigned int pca_k = 16;

// The factors of `estimate_robust_normals()`, chosen on the noisy cube of its test (three noise
// seeds: share of the points within two spacings of an edge whose normal is within 10 degrees
// of a face normal / mean error in degrees elsewhere) and its noisy sphere (mean error; PCA's is
// 2.76). With the four defaults: 0.89-0.93 / 2.64-2.83, sphere 1.96.

/// `estimate_robust_normals()`: the candidate planes and the final fit of a point come from its
/// `robust_normal_reach` × k nearest neighbors (the planes themselves from k). 1.5 gave
/// 0.85-0.89 / 3.37-3.65, 3 gave 0.91-0.93 / 2.20-2.39 with a 1.5 times larger query.
constexpr double robust_normal_reach = 2.;
/// `estimate_robust_normals()`: a point keeps its own neighborhood's plane when that plane's mean
/// squared residual is at most this many times σ̂², the median of all of them (a flat noisy
/// neighborhood scatters about it; one across an edge lies far above). 1.5 gave 0.91-0.95 near
/// the edges but 2.28 on the sphere (more points shifted off-center); 3 gave 0.80-0.85.
constexpr double robust_normal_flat_residual = 2.;
/// `estimate_robust_normals()`: a neighbor's plane is a candidate for a point only if the point
/// lies within this many σ̂ of it. 2 and 3 changed the shares by at most 0.02.
constexpr double robust_normal_band = 2.5;
/// `estimate_robust_normals()`: the final fit weighs each of the reach × k nearest by a Gaussian
/// of its distance to the chosen plane, with this many σ̂ as standard deviation: narrow enough
/// that the points of another face weigh next to nothing. 1 gave 0.88-0.92 / 3.00-3.25 (sphere
/// 2.34), 2 gave 0.88-0.91 / 2.50-2.67 (1.70), 3 gave 0.75-0.80 / 2.49-2.63 (1.48).
constexpr double robust_normal_kernel = 1.5;
/// `estimate_robust_normals()`: σ̂ is at least this fraction of the mean distance between
/// nearest neighbors, so that noise-free data (σ̂ = 0 on a flat grid) keep a band.
constexpr double robust_normal_noise_floor = 1e-3;

// --- shape-aware neighborhoods (ch. 1.3-1.5) ------------------------------------------------------

/// Sigmoid shift a of Definition 1. 0.75 with b = 1 gave the lowest or near-lowest averages on
/// all four models of Tables B.1-B.4 without empty neighborhoods (0.9 fails on two of them).
constexpr double sigmoid_a = 0.75;
/// Sigmoid steepness b of Definition 1 (see `sigmoid_a`).
constexpr double sigmoid_b = 1.;
/// The smallest k scanned per point, {6, ..., 20} as in §1.4 (after [Pau+03]).
constexpr std::size_t k_min = 6;
/// The largest k scanned per point (see `k_min`).
constexpr std::size_t k_max = 20;

// --- directional density weights (ch. 6) -----------------------------------------------------------

/// k of the relaxed neighborhoods of ch. 6.
constexpr std::size_t density_k = 12;
/// A tangent frame is degenerate (collinear neighbors) when its middle eigenvalue is below this
/// fraction of the largest: the relative accuracy of the eigen-solve is near 1e-15.
constexpr double collinear_ratio = 1e-12;

// --- MLS projection (ch. 4) and feature measures (ch. 7) -----------------------------------------

/// Total degree m of the local polynomial (4.4): 2, a quadric per point (ch. 7 used 3; see the MLS manual).
constexpr unsigned int mls_degree = 2;
/// Highest supported degree: 15 coefficients.
constexpr unsigned int mls_max_degree = 4;
/// M of §7.3: the automatic radius gives every point at least this many neighbors with
/// θ >= `mls_min_weight`; three times the 10 unknowns of a cubic, as the thesis argues.
constexpr std::size_t mls_min_neighbors = 30;
/// The weight θ a neighbor must reach to count among the M of §7.3.
constexpr double mls_min_weight = 0.1;
/// The automatic radius of the MLS projection and of the feature measures: the 0.9 quantile of
/// the samples' radii of §7.3, with the samples above it keeping their own radius, so that the
/// sparsest sample or one outlier does not set it for all (on CGAL's scanned building the
/// maximum is 13x the median distance to the 30th neighbor, the 0.9 quantile 2.1x). 1 gives the
/// thesis's rule, the largest radius. See the MLS manual.
constexpr double mls_radius_quantile = 0.9;
/// The MLS projection chooses, per point, among the radii `mls_adaptive_radius_factors` times
/// its automatic radius by the intersection of confidence intervals (see `Mls_surface`): wide
/// where the surface is smooth and the samples noisy, narrow at edges. false: the automatic
/// radius itself, as in the thesis. Not used by the feature measures, whose radii are those of §7.3.
constexpr bool mls_adaptive_radius = true;
/// The radii the adaptive projection tries, as factors of the automatic radius, smallest first:
/// a ladder of ratio sqrt(2) from 1/sqrt(2) to 2.
constexpr std::array<double, 4> mls_adaptive_radius_factors = {0.70710678118654752, 1., 1.41421356237309505, 2.};
/// Γ of the adaptive radius: each radius's projected height h_k gives the interval
/// h_k ± Γ σ_k; the largest radius before the intervals stop sharing a point is chosen. Larger
/// Γ smooths more and rounds edges more: in the MLS manual's study, Γ = 2 moves plain MLS farther
/// from the noisy cube's and fandisk's clean surfaces than their inputs, Γ = 0.5 reduces a noisy
/// sphere's error 2.7x where 1 reduces it 4.7x.
constexpr double mls_adaptive_confidence = 1.;
/// The noise level σ of the adaptive radius is the median residual of the fits at the smallest
/// radius over this many samples (evenly spread in index order; all samples if fewer).
constexpr std::size_t mls_noise_samples = 4096;
/// Step one stops when the foot point q moves less than this times r in one iteration.
constexpr double mls_tolerance = 1e-10;
/// Step one gives up after this many iterations (the last iterate is used, and reported).
constexpr std::size_t mls_max_iterations = 100;
/// r2 = r1 / 3 of §7.3, the second radius of μ^2rad.
constexpr double mls_second_radius_ratio = 1. / 3.;

// --- NVT denoising (ch. 8) ---------------------------------------------------------------------------

// §8.3.1 fixes α = 0.1, D = 3, ε = 2 ℓ_a (ℓ_a the mean distance to the 6 nearest neighbors) and
// ν = 2ε; τ, ρ and I are tuned per model there (τ in 0.25..0.4 on synthetic data, ρ in 0.8..0.95,
// high on CAD models, I in 20..100).

/// τ of the binary eigenvalue optimization (8.5). It hardly matters on the noisy cube of the tests.
constexpr double nvt_tau = 0.3;
/// ρ of the voters' cone (8.1): on the noisy cube of the tests 0.95 lowers the normal error of PCA
/// away from the edges most; 0.9 lowers it less, and 0.8 raises it by letting normals diffuse
/// across the edges (design_notes.md has the figures).
constexpr double nvt_rho = 0.95;
/// I, the iterations of Algorithm 5.
constexpr std::size_t nvt_iterations = 20;
/// α, the step of the position update (8.16).
constexpr double nvt_alpha = 0.1;
/// D, the damping of the position update (8.16).
constexpr double nvt_damping = 3.;
/// ε in units of ℓ_a, the mean distance to the `nvt_spacing_k` nearest neighbors.
constexpr double nvt_epsilon_in_spacing = 2.;
/// The k of ℓ_a.
constexpr std::size_t nvt_spacing_k = 6;
/// ν in units of ε.
constexpr double nvt_nu_in_epsilon = 2.;
/// The feature threshold of §8.2.2 on the covariance eigenvalues divided by ε²: it classifies
/// every point of a clean grid cube by its label (tested).
constexpr double nvt_feature_threshold = 0.05;
/// The normal bandwidth of W_ij (8.17), a factor of 1/δ²: the printed 16.
constexpr double nvt_normal_bandwidth = 16.;
/// The distance bandwidth of W_ij (8.17), a factor of 1/δ²: the printed 4.
constexpr double nvt_distance_bandwidth = 4.;
/// `Nvt_features::tangent_planes`: a neighbor's filtered tangent plane votes at a point when it
/// passes within this many σ̂ of it (σ̂: the noise of the input, as in `estimate_robust_normals()`).
/// On the noisy cube of the tests (noise 0.3 spacings) 1, 2 and 3 put every corner within 0.75
/// spacings of an output point and left the mean distance to the cube within 0.02 of each other;
/// 3 classified twice as many points edges as 1 (a band of 0.9 spacings reaches the row beside an
/// edge line), 2 keeps to the edge lines' noise.
constexpr double nvt_plane_band = 2.;
/// `Nvt_features::tangent_planes`: σ̂ is the median plane residual of at most this many points,
/// spread evenly over the spatial order (all points below it). On the 10^6 points of
/// `nvt_benchmark` the sample's σ̂ is the full one's within 0.08 % (the manual's Speed section);
/// the full pass cost a quarter of an iteration.
constexpr std::size_t nvt_noise_sample = 32768;

// --- variational shape approximation (ch. 5) ------------------------------------------------------

/// κ on the default measure (`Vsa_kappa_measure::saving_per_point`, plane metric): a split must
/// save, and a merge may cost, half a unit of deviation per point of the smaller side (a face
/// cut off saves about 1 a point; see the manual). With the mean measure, 0.1 was the
/// thesis-tuned value: it keeps the faces of all five regular polyhedra apart.
constexpr double vsa_kappa = 0.5;
/// h of the plane metric as a fraction of the bounding-box diagonal: a point this far from a
/// proxy's plane deviates as much as one whose normal is at right angles.
constexpr double vsa_distance_scale = 0.01;
/// τ of the plane metric: a point deviating more than this from every proxy that reaches it
/// (a normal at right angles, or one h off the plane) stays unassigned.
constexpr double vsa_outlier_threshold = 1.;
/// `estimate_vsa_parameters()`: a point whose neighbors' normal lines are at a mean squared
/// sine above this counts as clutter. Normals at random give 2/3; a plane's, under the noise
/// of CGAL's sample scans, a median of 0.07 (the building's labelled points, 10 neighbors).
constexpr double vsa_auto_clutter_scatter = 1. / 3.;
/// `estimate_vsa_parameters()`: τ is infinity only where at most this share of the points are
/// clutter-like and the data is noise-free. Measured shares (PCA or file normals, 10
/// neighbors): 0.9-1.9 % on the kitten, hippo1 and the fandisk and anchor samples, 3.1 % on
/// the synthetic L (3 % clutter), 27 % on CGAL's building and 28 % on the rotor's thin blades.
constexpr double vsa_auto_clutter_share = 0.1;
/// `estimate_vsa_parameters()`: data whose median deviation from the neighborhoods' planes is
/// at most this is noise-free (a normal 4° off, or a point 0.07 h off the plane). Measured:
/// 1.4e-4 and 8e-4 on the fandisk and anchor samples; 0.011-0.035 on the kitten, hippo1, the
/// building, the rotor and the synthetic L (noise 0.3 spacing).
constexpr double vsa_auto_noise_free_deviation = 0.005;
/// `estimate_vsa_parameters()`: κ is at least this many times the median deviation of a point
/// from its neighborhood's plane. For Gaussian noise across a face, a cut into the two sides
/// of its plane saves 2/π of the face's mean deviation per point, 4/π per point of either side
/// (what the saving-per-point κ is compared with), while the median deviation is about a third
/// of that mean (the median of a squared Gaussian is 0.455 of its mean, and a plane fitted to
/// a point and its 10 neighbors absorbs 3/11 of it): the cut saves about 3.9 times the median,
/// and 8 times is twice that.
constexpr double vsa_auto_kappa_per_deviation = 8.;
/// The smallest region of the plane metric, as a share of the points (at least 3 points).
constexpr double vsa_min_region_share = 0.001;
/// The proxies seeded before the first flood.
constexpr std::size_t vsa_initial_proxies = 1;
/// The most floods of one segmentation.
constexpr std::size_t vsa_max_floods = 100;
/// k of the segmentation graph (symmetrized k nearest neighbors).
constexpr std::size_t vsa_k = 10;
/// A reconstructed vertex farther than this fraction of the bounding-box diagonal from the points
/// witnessing its triple is replaced by their centroid.
constexpr double vsa_max_vertex_offset = 0.1;
/// The witness neighborhoods of the reconstruction: twice the segmentation graph's 10. With 10,
/// no point of a randomly sampled cube (6,000 points) saw all three faces at one of its corners.
constexpr std::size_t vsa_witness_k = 20;
/// Seconds the mixed-integer solve of the PolyFit reconstruction may take (the search stops
/// there and keeps its best feasible solution, if any).
constexpr double vsa_mip_time_limit = 60.;
/// The most planes PolyFit is run on. Its candidate faces come from cutting every plane by
/// every other, and their number, and the program's, grows about as the cube of the planes:
/// on 348 planes (a VSA of the fandisk with κ = 0.01) one run took 12 minutes.
constexpr std::size_t vsa_polyfit_max_planes = 64;

} // namespace defaults

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_DEFAULTS_H
