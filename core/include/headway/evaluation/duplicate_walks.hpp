// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Walks of a set that repeat an earlier one: the same recording, byte for byte (under its own
// name or another), in a row that asks for the same analysis (dataset, directions, declination,
// plan, profile, K). A dataset that ships a trace twice would otherwise weigh it twice.
#include <optional>
#include <vector>

#include "headway/evaluation/walk_manifest.hpp"

namespace headway {

/// Per walk, the index of the first earlier walk it repeats; nullopt for the first of each. Only
/// recordings that are regular files are compared (a folder recording never repeats); files that
/// cannot be read are left to the analysis to report.
std::vector<std::optional<std::size_t>> find_repeated_walks(const std::vector<WalkEntry>& walks);

}  // namespace headway
