// The typeface of every text VTK draws (frame captions, titles, colour bars, legends, charts): a
// TrueType file set once at start (app: assets/fonts/ui.ttf, else Debian's DejaVu Sans), or VTK's
// built-in Arial where none is set (the render tests' golden image uses that one).
#pragma once

#include <filesystem>

class vtkTextProperty;

namespace render {

// Call before any thread draws. An empty path restores VTK's Arial.
void use_font_file(const std::filesystem::path& file);
const std::filesystem::path& font_file();

// Sets p's typeface to the font in use (VTK headers stay in render/ sources).
void apply_font(vtkTextProperty* p);

}  // namespace render
