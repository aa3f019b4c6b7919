// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The files `headway-cli run` writes: steps.csv and summary.json.
#include <nlohmann/json.hpp>
#include <string>

#include "headway/pdr/pdr.hpp"
#include "headway/io/recording.hpp"

namespace headway::cli {

/// The recording part of summary.json: format, sample counts and rates, metadata, truth.
nlohmann::json describe_recording(const Recording& rec);

/// The PDR part of summary.json: heading source, steps, distance, start point and time.
nlohmann::json describe_pdr(const PdrResult& pdr);

/// Warnings of reading and processing, as "file:line: warning: message" strings.
nlohmann::json describe_warnings(const Recording& rec, const PdrResult& pdr);

}  // namespace headway::cli
