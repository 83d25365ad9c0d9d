#pragma once
#include "omni3d/low/low.h"

inline int high() { return low() + 1; }
