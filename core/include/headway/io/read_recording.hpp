// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading recordings: every format Headway knows, detected from content or forced.
#include <optional>
#include <string>
#include <string_view>

#include "headway/io/recording.hpp"
#include "headway/io/text_scan.hpp"

namespace headway {

/// Detects the format of a file or folder from its content. Throws InputError when unknown.
RecordingFormat detect_recording_format(const std::string& path);

/// Reads a recording (file or folder). Throws InputError on bad input; warnings end up in
/// Recording::warnings. A text file is mapped, not copied, and parsed in place; `progress` hears
/// how far the IPIN and MS readers are (and may throw to stop them).
Recording read_recording(const std::string& path, std::optional<RecordingFormat> format = std::nullopt,
                         const ReadProgress& progress = {});

// The individual readers. Text readers take the file content and its path (for messages);
// `progress` is called every few megabytes with how far the reader is.
Recording read_ipin_log(std::string_view text, const std::string& path, const ReadProgress& progress = {});
Recording read_msilc_trace(std::string_view text, const std::string& path, const ReadProgress& progress = {});
Recording read_plain_csv(std::string_view text, const std::string& path);
Recording read_phyphox_folder(const std::string& folder);
Recording read_sensor_logger_folder(const std::string& folder);

/// Shared last step of every reader: sorts the truth by time, converts geodetic truth to local
/// east/north metres (origin: first truth point) and moves planar truth's origin to its first point.
/// Throws InputError when a required stream (accelerometer, gyroscope) is empty.
void finish_recording(Recording& rec);

}  // namespace headway
