#pragma once
/// The overlay layer: one locked Inkscape layer, drawn last, that shows what detect found
/// (arrangement paths dashed, reflection axes, rotation and scaling centres, translations, and a
/// mark per element, coloured per class) and holds the record Edit/Brush read later
/// (tag_schema.h).
#include <pugixml.hpp>

#include "colour.h"
#include "tag_context.h"
#include "vecsym/pipeline.h"

namespace vecsym {

struct OverlayOptions {
  /// Colour of symmetry axes and centres (default #e0218aff, magenta).
  Rgba symmetry_colour_ = 0xe0218affu;
  /// Stroke width as a fraction of the scene size (default 0.002).
  double stroke_width_ = 0.002;
  /// Most symmetries drawn, those of largest coverage first (default 12; 0 draws all).
  int max_drawn_symmetries_ = 12;
};

/// Colour of class `index` (a fixed palette of 10 distinguishable colours, cycled).
Rgba class_colour(std::size_t index);

/// Append the overlay layer as the last child of `root`; returns the number of items drawn.
int draw_overlay(pugi::xml_node root, const Detection& detection, TagContext& context,
                 const OverlayOptions& options);

}  // namespace vecsym
