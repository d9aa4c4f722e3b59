// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_FEATURE_LABELING_H
#define CGAL_POINT_SET_PROCESSING_EXT_FEATURE_LABELING_H

/// \file feature_labeling.h
/// Turning a per-point feature measure into labels, and scoring a measure against ground-truth
/// labels (ROC AUC, precision at the true feature count): what comparisons of feature detectors
/// (ch. 7, ch. 8) need.

#include <CGAL/Point_set_processing_ext/internal/validation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtFeatures
/// The class of a point of a piecewise smooth surface: the ground truth of the synthetic point
/// sets, and what the denoising's classification (§8.2.2) writes to its `nvt_feature_map` (as an
/// int: 0, 1, 2).
enum class Feature_label : std::uint8_t
{
  face = 0,  ///< inside a face (or on a smooth surface): a flat point
  edge = 1,  ///< on an edge where two faces meet
  corner = 2 ///< on a vertex where three or more faces meet
};

/// \ingroup PkgPointSetProcessingExtFeatures
/// Labels the points whose measure is at least `threshold`. NaN values (points a measure could
/// not evaluate) are never labeled.
inline std::vector<bool> label_above(const std::vector<double>& measure, double threshold)
{
  std::vector<bool> labels(measure.size());
  for(std::size_t i = 0; i < measure.size(); ++i)
    labels[i] = measure[i] >= threshold;
  return labels;
}

/// \cond SKIP_IN_MANUAL
namespace internal {
// Labels the `count` largest finite values (fewer if there are fewer), ties by smaller index.
inline std::vector<bool> label_largest(const std::vector<double>& measure, std::size_t count)
{
  std::vector<std::size_t> finite;
  for(std::size_t i = 0; i < measure.size(); ++i)
    if(!std::isnan(measure[i]))
      finite.push_back(i);
  std::stable_sort(finite.begin(), finite.end(), [&](std::size_t a, std::size_t b) { return measure[a] > measure[b]; });
  std::vector<bool> labels(measure.size(), false);
  for(std::size_t k = 0; k < (std::min)(count, finite.size()); ++k)
    labels[finite[k]] = true;
  return labels;
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtFeatures
/// Labels the `fraction` of points with the largest measure: round(fraction · n) of the n
/// finite values, ties at the cut broken by smaller index. NaN values are never labeled.
/// \throws std::invalid_argument if `fraction` is not in [0, 1].
inline std::vector<bool> label_top_fraction(const std::vector<double>& measure, double fraction)
{
  internal::require(fraction >= 0. && fraction <= 1., "fraction", "in [0, 1]", fraction);
  const auto nb_finite = std::count_if(measure.begin(), measure.end(), [](double v) { return !std::isnan(v); });
  return internal::label_largest(measure, std::size_t(std::llround(fraction * double(nb_finite))));
}

/// \ingroup PkgPointSetProcessingExtFeatures
/// The area under the ROC curve of `score` as a detector of `positive`: the probability that a
/// random positive point scores higher than a random negative one, ties counting one half
/// (the Mann-Whitney statistic). 1 is a perfect ranking, 0.5 a random one. Points with a NaN
/// score count as scoring below every other point.
/// \throws std::invalid_argument if the sizes differ or either class is empty.
inline double roc_auc(const std::vector<double>& score, const std::vector<bool>& positive)
{
  internal::require(score.size() == positive.size(), "positive", "as long as score", positive.size());
  const std::size_t n = score.size();
  const auto key = [&](std::size_t i) { return std::isnan(score[i]) ? -HUGE_VAL : score[i]; };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  // Sum of the (tie-averaged) ranks of the positives.
  double rank_sum = 0.;
  std::size_t nb_positive = 0;
  for(std::size_t begin = 0; begin < n;) {
    std::size_t end = begin;
    while(end < n && key(order[end]) == key(order[begin]))
      ++end;
    const double mean_rank = 0.5 * double(begin + 1 + end); // ranks begin+1 .. end
    for(std::size_t k = begin; k < end; ++k)
      if(positive[order[k]]) {
        rank_sum += mean_rank;
        ++nb_positive;
      }
    begin = end;
  }
  const std::size_t nb_negative = n - nb_positive;
  internal::require(nb_positive > 0 && nb_negative > 0, "positive", "holding both classes", nb_positive);
  const double np = double(nb_positive), nn = double(nb_negative);
  return (rank_sum - np * (np + 1.) / 2.) / (np * nn);
}

/// \ingroup PkgPointSetProcessingExtFeatures
/// The fraction of true positives among the `count` highest-scoring points (ties by smaller
/// index): precision at the true feature count when `count` is the number of positives.
/// \throws std::invalid_argument if the sizes differ or `count` is 0 or above the size.
inline double precision_at(const std::vector<double>& score, const std::vector<bool>& positive, std::size_t count)
{
  internal::require(score.size() == positive.size(), "positive", "as long as score", positive.size());
  internal::require(count >= 1 && count <= score.size(), "count", "in [1, size]", count);
  const std::vector<bool> top = internal::label_largest(score, count);
  std::size_t hits = 0, labeled = 0;
  for(std::size_t i = 0; i < score.size(); ++i)
    if(top[i]) {
      ++labeled;
      hits += positive[i];
    }
  return labeled ? double(hits) / double(labeled) : 0.;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_FEATURE_LABELING_H
