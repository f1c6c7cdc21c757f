#pragma once
// A contact sheet: one labelled tile per sweep variant, the same frame of each, in a grid, as PNG.
// Tiles are read back from the frames on disk (EXR as linear, PNG decoded from sRGB), scaled, and
// labelled in a dark band across their top, as the burn-in's box; a variant without a frame gets a
// dark tile saying why.

#include <optional>
#include <string>
#include <vector>

namespace hashire::sequence {

struct SheetTile {
  std::string label;                 // e.g. "12.0 km/h"
  std::optional<std::string> image;  // the frame file; none for a failed variant
  std::string note;                  // shown under the label when there is no image
};

// Throws UserError naming a tile's file when it cannot be read, or the sheet's path when it cannot
// be written. `tileWidth` 0 = the first image's width, at most 480.
void writeContactSheet(const std::string& path, const std::vector<SheetTile>& tiles, int columns, int tileWidth = 0);

}  // namespace hashire::sequence
