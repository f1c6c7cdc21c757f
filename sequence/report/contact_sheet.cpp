#include "sequence/report/contact_sheet.h"

#include <stdexcept>

#include "base/user_error.h"
#include "renderer/film.h"
#include "renderer/image_library.h"
#include "renderer/image_output.h"
#include "sequence/report/report_fonts.h"

// The pixels are OIIO's ImageBufAlgo's, in the image library (renderer/oiio/oiio_tile_sheet.cpp);
// the sheet is then written as a frame is (render::writeImage: the one sRGB encoder, through an
// AtomicFile).

namespace hashire::sequence {

void writeContactSheet(const std::string& path, const std::vector<SheetTile>& tiles, int columns, int tileWidth) {
  render::TileSheet sheet{.tiles = {}, .columns = columns, .tileWidth = tileWidth, .font = kReportFont, .fontPackage = kReportFontPackage};
  for (const auto& t : tiles) {
    // A frame's tile says what it is; a failed variant's also why it has no frame.
    if (t.image)
      sheet.tiles.push_back({{t.label}, t.image});
    else
      sheet.tiles.push_back({{t.label, t.note}, std::nullopt});
  }
  render::Film film;
  std::string unreadable;
  const std::string why = render::imageLibrary().composeTileSheet(sheet, film, unreadable);
  if (!unreadable.empty()) throw UserError(SourceLocation{unreadable, 0, 0, {}}, why);
  if (!why.empty()) throw std::runtime_error(why);
  render::writeImage(film, path, {}, {});
}

}  // namespace hashire::sequence
