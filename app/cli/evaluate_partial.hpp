// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A shard's partial result (`evaluate --shard K/N` writes OUT/partial.json) and the merge of such
// results (`evaluate --merge DIR...`): every walk's entry and scores under every variant, exactly
// (doubles round-trip through JSON), so that the merged summary equals a single run's.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "headway/evaluation/walk_set.hpp"

namespace headway::cli {

struct PartialResult {
  std::vector<std::string> args;   ///< the evaluate arguments, without --shard and --out
  std::size_t shard = 1, shards = 1;
  std::size_t walks_in_set = 0;
  std::vector<std::size_t> indices;  ///< each walk's index in the whole set
  std::vector<WalkEntry> walks;
  WalkSetResult result;            ///< the shard's walks only, in `indices`' order
  std::string dir;                 ///< the folder it was read from (its walks/ outputs)
};

nlohmann::json partial_json(const PartialResult& p);
/// Throws InputError naming the file when it is not a partial result of this format.
PartialResult read_partial(const std::string& dir);

/// The whole set again from its shards: checks they come from one command with the same set and
/// together cover each walk exactly once; throws UsageError saying what is missing or doubled.
PartialResult merge_partials(const std::vector<PartialResult>& parts);

}  // namespace headway::cli
