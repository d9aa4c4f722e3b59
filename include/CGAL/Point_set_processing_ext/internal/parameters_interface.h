// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's own named parameters, one line each: (tag type, tag value, function name).
// Included several times by named_parameters.h with different definitions of the macro;
// deliberately without include guard. Add a parameter here and it is available everywhere.

PSX_add_named_parameter(neighborhood_t, neighborhood, neighborhood)
PSX_add_named_parameter(sigmoid_a_t, sigmoid_a, sigmoid_a)
PSX_add_named_parameter(sigmoid_b_t, sigmoid_b, sigmoid_b)
PSX_add_named_parameter(k_min_t, k_min, k_min)
PSX_add_named_parameter(k_max_t, k_max, k_max)
PSX_add_named_parameter(density_weight_t, density_weight, density_weight)
PSX_add_named_parameter(weight_normalization_t, weight_normalization, weight_normalization)
PSX_add_named_parameter(rbf_orientation_t, rbf_orientation, rbf_orientation)
PSX_add_named_parameter(omega_normalization_t, omega_normalization, omega_normalization)
PSX_add_named_parameter(mls_min_neighbors_t, mls_min_neighbors, mls_min_neighbors)
PSX_add_named_parameter(per_point_radius_t, per_point_radius, per_point_radius)
PSX_add_named_parameter(shape_aware_t, shape_aware, shape_aware)
PSX_add_named_parameter(mls_tolerance_t, mls_tolerance, mls_tolerance)
PSX_add_named_parameter(projected_normal_map_t, projected_normal_map, projected_normal_map)
PSX_add_named_parameter(second_radius_t, second_radius, second_radius)
PSX_add_named_parameter(nvt_tau_t, nvt_tau, nvt_tau)
PSX_add_named_parameter(nvt_rho_t, nvt_rho, nvt_rho)
PSX_add_named_parameter(feature_threshold_t, feature_threshold, feature_threshold)
PSX_add_named_parameter(nvt_nu_t, nvt_nu, nvt_nu)
PSX_add_named_parameter(nvt_alpha_t, nvt_alpha, nvt_alpha)
PSX_add_named_parameter(nvt_damping_t, nvt_damping, nvt_damping)
PSX_add_named_parameter(feature_map_t, feature_map, feature_map)
PSX_add_named_parameter(nvt_automatic_tau_t, nvt_automatic_tau, nvt_automatic_tau)
PSX_add_named_parameter(nvt_automatic_rho_t, nvt_automatic_rho, nvt_automatic_rho)
PSX_add_named_parameter(nvt_normal_bandwidth_t, nvt_normal_bandwidth, nvt_normal_bandwidth)
PSX_add_named_parameter(nvt_distance_bandwidth_t, nvt_distance_bandwidth, nvt_distance_bandwidth)
PSX_add_named_parameter(vsa_kappa_t, vsa_kappa, vsa_kappa)
PSX_add_named_parameter(vsa_kappa_measure_t, vsa_kappa_measure, vsa_kappa_measure)
PSX_add_named_parameter(vsa_split_rule_t, vsa_split_rule, vsa_split_rule)
PSX_add_named_parameter(vsa_weighting_t, vsa_weighting, vsa_weighting)
PSX_add_named_parameter(initial_proxies_t, initial_proxies, initial_proxies)
PSX_add_named_parameter(proxy_map_t, proxy_map, proxy_map)
