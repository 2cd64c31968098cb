// draw_input - `dexrot draw`'s input on arbitrary bytes (tools/dexrot/draw.hpp).
//
// The bytes are the file `dexrot draw FILE` reads: an oracle query or a corpus
// entry. Findings (abort):
//  - draw_svg_text throwing anything but dexrot::io::InputError (an exception of
//    the core or of nlohmann is a bug: draw must give the oracle's error);
//  - an InputError with an empty message;
//  - a picture that is not one SVG document (it must start with "<svg" and
//    end with "</svg>\n").
// (draw asks the oracle first, so a query the oracle refuses is refused with
// the oracle's code and message; an "internal" answer surfaces as a
// std::runtime_error, a finding.)
// Crashes (the stack overflow of issue 11 item 4 on deep nesting), hangs and
// sanitizer reports are found by the engine. Dictionary: draw_input.dict.
#include "harness.hpp"

#include "draw.hpp"

#include "dexrot/io/errors.hpp"

#include <string>
#include <string_view>

namespace {

using dexrot::fuzz::fail;

constexpr std::string_view kHarness = "draw_input";

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string excerpt(text.substr(0, 2048));
  std::string svg;
  try {
    svg = dexrot::tool::draw_svg_text(text);
  } catch (const dexrot::io::InputError& e) {
    if (std::string_view(e.what()).empty()) fail(kHarness, "an InputError without a message\ninput: " + excerpt);
    return 0;
  } catch (const std::exception& e) {
    fail(kHarness, std::string("draw threw ") + e.what() + " (not an InputError)\ninput: " + excerpt);
  } catch (...) {
    fail(kHarness, "draw threw something that is not a std::exception\ninput: " + excerpt);
  }
  if (svg.rfind("<svg", 0) != 0 || !ends_with(svg, "</svg>\n"))
    fail(kHarness, "the picture is not one SVG document\ninput: " + excerpt + "\nsvg: " + svg.substr(0, 512));
  return 0;
}
