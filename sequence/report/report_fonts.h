#pragma once
// The reports' typeface, DejaVu Sans from Debian's fonts-dejavu-core: the plots' text (cairo, the
// faces loaded with FreeType) and the contact sheet's labels (OIIO's render_text, also FreeType).
// One place, so that a missing font is reported the same way by both.

namespace hashire::sequence {

inline constexpr const char* kReportFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kReportBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
inline constexpr const char* kReportFontPackage = "Debian: fonts-dejavu-core";

}  // namespace hashire::sequence
