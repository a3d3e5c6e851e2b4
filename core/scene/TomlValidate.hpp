#pragma once
// Validation of one TOML table against a SectionSchema: the only place that knows both.
#include <toml.hpp>

#include <string>

#include "common/Params.hpp"
#include "common/Schema.hpp"

namespace bedshear {

// "file:line" of a value, or the file alone when toml11 has no location for it.
std::string where(const toml::value& v, const std::string& file);

// Parses TOML text after refusing nesting deeper than kMaxTomlDepth (InputError naming `name`
// and the line); toml::syntax_error passes through for the caller to word.
toml::value parse_toml(const std::string& text, const std::string& name);

// Converts and checks every key of `table` (unknown keys, types, bounds) and fills defaults.
// `label` names the table in messages, e.g. "[effects.contacts]" or "[[grains]] #2".
Params validate_table(const toml::value& table, const SectionSchema& schema,
                      const std::string& label, const std::string& file);

// Validates `text` (TOML key = value lines, no table header) against `schema`.
Params parse_params_text(const std::string& text, const SectionSchema& schema,
                         const std::string& label, const std::string& name);

}  // namespace bedshear
