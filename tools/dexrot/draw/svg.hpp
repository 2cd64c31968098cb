// svg.hpp - the SVG writer: lays out the panels of a Picture, fits each into
// its viewBox (y flipped), clips every primitive exactly, places labels, and
// writes the legend and the exact values.
#pragma once

#include "scene.hpp"

#include <string>

namespace dexrot::tool::drawing {

/// The SVG document of `pic` (the layout fields of its panels are set).
std::string render(Picture& pic);

}  // namespace dexrot::tool::drawing
