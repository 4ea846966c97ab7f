#include "furrow/region/segment_grid.h"  // moved to the public include path (shared with furrow::merge)
