#pragma once
// The atomic file output of the graph library (furrow/graph/atomic_file.h), under the mesh
// library's names: mesh writers and the commands that use them stage and commit through it.
#include <furrow/graph/atomic_file.h>

namespace furrow::mesh {

using graph::AtomicFileSet;
using graph::checkWritableTarget;
using graph::writeBytes;
using graph::writeFileAtomically;

}  // namespace furrow::mesh
