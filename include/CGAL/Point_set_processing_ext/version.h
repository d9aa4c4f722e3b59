// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VERSION_H
#define CGAL_POINT_SET_PROCESSING_EXT_VERSION_H

/// \file version.h
/// The package version. This is the only place where it is written: CMake reads it from here.

/// \ingroup PkgPointSetProcessingExtRef
/// Major version of the package.
#define CGAL_POINT_SET_PROCESSING_EXT_VERSION_MAJOR 0
/// \ingroup PkgPointSetProcessingExtRef
/// Minor version of the package.
#define CGAL_POINT_SET_PROCESSING_EXT_VERSION_MINOR 1
/// \ingroup PkgPointSetProcessingExtRef
/// Patch version of the package.
#define CGAL_POINT_SET_PROCESSING_EXT_VERSION_PATCH 0

#endif // CGAL_POINT_SET_PROCESSING_EXT_VERSION_H
