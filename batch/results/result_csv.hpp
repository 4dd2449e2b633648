// The result CSV writer: fixed column order and number format so the bytes are reproducible.
// Header: config,<swept keys...>,episode,seed,status,<metric columns in registry order>,message
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// snprintf("%.*f", decimals); NaN -> "" (not measured); +inf -> "inf"; -inf -> "-inf". A value
// that rounds to zero prints without a minus sign ("0.000", never "-0.000").
std::string formatMetric(double value, int decimals);

// RFC 4180: a field with a comma, double quote, CR or LF is wrapped in double quotes, with
// inner quotes doubled; any other field is written as is.
std::string csvField(std::string_view text);

// The column names, in order.
std::vector<std::string> resultColumns(const std::vector<std::string>& swept_keys);

// One line (without its "\n") from already formatted cells, each passed through csvField.
std::string csvLine(const std::vector<std::string>& cells);

// The cells of one row; `config` is the row's configuration (its swept values).
std::vector<std::string> resultCells(const EpisodeRow& row, const Scenario& config,
                                     const std::vector<std::string>& swept_keys);

// The whole file: header, then one line per row in the given order; lines end in "\n".
std::string resultCsv(const ScenarioSet& set, const std::vector<EpisodeRow>& rows);

}  // namespace ab
