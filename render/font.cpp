#include "render/font.h"

#include <vtkTextProperty.h>

namespace render {

namespace {
std::filesystem::path& chosen() {
  static std::filesystem::path file;
  return file;
}
}  // namespace

void use_font_file(const std::filesystem::path& file) { chosen() = file; }
const std::filesystem::path& font_file() { return chosen(); }

void apply_font(vtkTextProperty* p) {
  if (chosen().empty()) {
    p->SetFontFamilyToArial();
  } else {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(chosen().c_str());
  }
}

}  // namespace render
