// VTK's own error lines (vtkExecutive "returned failure for request", 20 lines of
// vtkInformation) are not messages for our users: while a writer runs they are switched off,
// and the failure is reported once, by us, from the writer's error code.
#pragma once
#include <vtkErrorCode.h>
#include <vtkObject.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace ancf::render {

class QuietVtk {
 public:
  QuietVtk() : was_(vtkObject::GetGlobalWarningDisplay()) { vtkObject::GlobalWarningDisplayOff(); }
  ~QuietVtk() { vtkObject::SetGlobalWarningDisplay(was_); }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;

 private:
  vtkTypeBool was_;
};

/// "cannot write PATH: REASON" for a VTK writer's error code (REASON from errno where VTK
/// only says "FileWriteError" or "OutOfDiskSpaceError").
inline std::string vtkWriteFailure(const std::string& path, unsigned long code, int err) {
  std::string why = code == vtkErrorCode::OutOfDiskSpaceError ? "no space left on device"
                    : err != 0                                ? std::string(std::strerror(err))
                                                              : vtkErrorCode::GetStringFromErrorCode(code);
  return "cannot write " + path + ": " + why;
}

}  // namespace ancf::render
