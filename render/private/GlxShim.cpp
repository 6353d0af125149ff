// GLX entry points for a process that renders through OSMesa with no X server (docs/building.md,
// "OSMesa"). Debian's VTK 9.1 is built for GLX, and its GLEW fetches GL
// functions through glXGetProcAddressARB and checks glXGetCurrentDisplay/glXQueryVersion in
// glewInit. This file defines those symbols to forward to OSMesa; linked only into the headless
// executables (ancf, render tests, benchmarks), which set ENABLE_EXPORTS so that the symbols win
// global lookup. Never link it into the GUI.
#include <GL/osmesa.h>

#include <string_view>

extern "C" {

typedef void (*AncfGlProc)();

void* glXGetCurrentDisplay();
int glXQueryVersion(void*, int*, int*);
const char* glXGetClientString(void*, int);
const char* glXQueryExtensionsString(void*, int);

__attribute__((visibility("default"))) AncfGlProc glXGetProcAddressARB(const unsigned char* name) {
  const std::string_view n(reinterpret_cast<const char*>(name));
  // GLEW also fetches the GLX functions it checks through this entry point: hand out ours.
  if (n == "glXGetCurrentDisplay") return reinterpret_cast<AncfGlProc>(&glXGetCurrentDisplay);
  if (n == "glXQueryVersion") return reinterpret_cast<AncfGlProc>(&glXQueryVersion);
  if (n == "glXGetClientString") return reinterpret_cast<AncfGlProc>(&glXGetClientString);
  if (n == "glXQueryExtensionsString") return reinterpret_cast<AncfGlProc>(&glXQueryExtensionsString);
  if (n.substr(0, 3) == "glX") return nullptr;  // no other GLX here
  return reinterpret_cast<AncfGlProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}

__attribute__((visibility("default"))) AncfGlProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

__attribute__((visibility("default"))) void* glXGetCurrentDisplay() {
  static int dummyDisplay = 0;  // non-null: GLEW only checks that there is one
  return &dummyDisplay;
}

__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) { return "ancf OSMesa"; }

__attribute__((visibility("default"))) const char* glXQueryExtensionsString(void*, int) { return ""; }

}  // extern "C"
