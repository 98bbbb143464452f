// Must not compile: the multibody layer sees its own headers and those of core, math and
// elements, not the system layer above it (src/CMakeLists.txt). CTest
// layering_upward_include_does_not_compile builds this and expects the missing header.
#include "odyn/system/Model.h"
