// The Lacey index lives with the other mixing measures in sim/analysis/mixing.h (lacey_mixing,
// lacey_index); this header stays for the code that includes it by its old name.
#pragma once

#include "sim/analysis/mixing.h"
