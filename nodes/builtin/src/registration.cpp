#include "registration.h"

namespace furrow::nodes {
std::vector<Registrar>& builtinRegistrars() {
  static std::vector<Registrar> registrars;
  return registrars;
}
}  // namespace furrow::nodes
