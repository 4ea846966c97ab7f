#include "furrow/graph/version.h"

namespace furrow::graph {
SdkVersion sdkVersion() { return {FURROW_SDK_VERSION_MAJOR, FURROW_SDK_VERSION_MINOR}; }
}  // namespace furrow::graph
