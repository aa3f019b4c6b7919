// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walks in the walk-set report: the worst of each method, with their trajectories, and every
// walk in one table that sorts by any column and filters by group and method (a small inline
// script, no other file: it works from file://).
#include <QString>

#include "headway/widgets/walk_set_report.hpp"

namespace headway::widgets {

/// A relative path as a URL (each part percent-encoded, the slashes kept).
QString relative_url(const QString& path);

/// Text as HTML, with line breaks in place of spaces so that no line runs past ~800 characters.
QString escaped_wrapped(const QString& text);

/// The walks among the kWorstWalksListed worst (highest mean error) of any method, as figures
/// (the trajectories, loaded lazily) captioned with each method's error; and how many more walks
/// there are.
QString worst_walks_html(const WalkSetReport& r);

/// Every walk, a row each: dataset, group, walk (linked to its outputs), steps, length, truth
/// points, each method's mean error (the row's best marked), status, and its trajectories. With
/// the controls that filter it and the script that sorts and filters it.
QString walks_table_html(const WalkSetReport& r);

}  // namespace headway::widgets
