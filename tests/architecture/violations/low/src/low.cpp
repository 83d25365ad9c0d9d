#include "omni3d/low/low.h"

#include <embree3/rtcore.h>
#include <fstream>
#include "omni3d/high/high.h"

int low() { return 1; }
