// VtkErrors: VTK's error messages of some objects collected as text (for the exceptions of the
// VTK file writers and readers, vtk_export.cpp and vtk_import.cpp) instead of printed. Private to
// render/ (it includes VTK).
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <initializer_list>
#include <string>

namespace render::detail {

// Collects the messages of VTK's error macro on some objects (instead of printing them) from the
// time it is made: the first line after "Class (0x...): " of each, joined by "; ". The text belongs
// to the command, so an observer that outlives this object never writes to freed memory.
class VtkErrors {
 public:
  explicit VtkErrors(std::initializer_list<vtkObject*> objects) : text_(new std::string) {
    callback_->SetClientData(text_);
    callback_->SetClientDataDeleteCallback([](void* t) { delete static_cast<std::string*>(t); });
    callback_->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* text = static_cast<std::string*>(client);
      std::string m = call ? static_cast<const char*>(call) : "";
      // "ERROR: In file, line N\nClass (0x...): message\n\n"
      if (const auto nl = m.find('\n'); nl != std::string::npos) m.erase(0, nl + 1);
      if (const auto colon = m.find("): "); colon != std::string::npos) m.erase(0, colon + 3);
      if (const auto nl = m.find('\n'); nl != std::string::npos) m.erase(nl);  // a dump may follow
      if (!text->empty()) *text += "; ";
      *text += m;
    });
    for (vtkObject* o : objects)
      if (o) o->AddObserver(vtkCommand::ErrorEvent, callback_);
  }
  vtkCommand* command() { return callback_; }
  bool any() const { return !text_->empty(); }
  const std::string& text() const { return *text_; }

 private:
  std::string* text_;  // owned by callback_
  vtkNew<vtkCallbackCommand> callback_;
};

}  // namespace render::detail
