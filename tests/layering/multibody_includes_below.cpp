// The control of layering_upward_include_does_not_compile: with the same include roots,
// the multibody layer's own and lower headers compile.
#include "odyn/elements/ElementRegistry.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/Body.h"

int odynLayerProbe() { return odyn::kCoordsPerBody; }
