// Fuzz target: the rig loader (graph/serialization.h) over the builtin node types.
// Contract checked: any text either loads or throws RigLoadError (nothing else escapes); a rig
// that loads saves to text that loads again and saves to the same text (save -> load -> save is
// the identity, as serialization.h promises). Nothing is evaluated (computes read files).
#include "fuzz_support.h"

#include <furrow/graph/errors.h>
#include <furrow/graph/serialization.h>
#include <furrow/nodes/builtin.h>

using namespace furrow;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static graph::Registry& registry = nodes::builtinRegistry();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::unique_ptr<graph::Graph> loaded;
  try {
    loaded = graph::loadRigText(text, "fuzz.json", "/nonexistent-furrow-fuzz", registry);
  } catch (const graph::RigLoadError&) { return 0; }
  const std::string saved = graph::saveRigText(*loaded);
  std::unique_ptr<graph::Graph> reloaded;
  try {
    reloaded = graph::loadRigText(saved, "saved.json", "/nonexistent-furrow-fuzz", registry);
  } catch (const graph::RigLoadError& e) {
    fuzz::contractViolated(std::string("a saved rig does not load again: ") + e.what() + "\n" + saved);
  }
  if (graph::saveRigText(*reloaded) != saved) { fuzz::contractViolated("save -> load -> save changed the text:\n" + saved); }
  return 0;
}
