// draw.hpp - `dexrot draw`: an SVG picture of one oracle query (SPEC 4) or of
// one corpus entry (SPEC 5), showing the input and what dexrot computed for it.
//
// Drawings are the only place dexrot rounds, and only to draw: every value is
// computed exactly by the core (the same templates the oracle runs); the SVG
// coordinates are fixed-point decimals obtained from the exact rationals by
// integer arithmetic, and the values printed in the picture are exact.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace dexrot::tool {

/// The SVG document for `input`: an oracle query object ({"op": ..., ...}) or a
/// corpus entry (an object with an "input" query; its claim, reading and
/// statement become the title). Bad input throws dexrot::io::InputError with the
/// code and message the oracle gives for the same query (plus draw's own
/// checks, e.g. the optional track field "sC"); an op without a picture
/// ("ops") throws unsupported.
std::string draw_svg(const nlohmann::json& input);

/// Parses `text` as one JSON value (malformed JSON: InputError parse, with the
/// oracle's "malformed JSON: ..." message) and draws it.
std::string draw_svg_text(std::string_view text);

/// The ops draw_svg pictures, sorted.
std::vector<std::string> drawable_ops();

}  // namespace dexrot::tool
