// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Parsing the numeric fields of one record, with a message saying what is wrong.
#include <span>
#include <string>
#include <string_view>

#include "headway/io/text_scan.hpp"

namespace headway {

/// Reads out.size() numbers from the cursor. On failure returns false and sets `problem`
/// (which field, what is wrong); `missing` tells whether the record simply ended early.
bool read_number_fields(FieldCursor& fields, std::span<double> out, std::string_view record,
                        std::string& problem, bool& missing, bool decimal_comma = false);

}  // namespace headway
