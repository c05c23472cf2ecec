// Every check kind a scenario can name: the lists of the files of validation/checks/, in the
// order of the reference table of docs/validation.md.
#include "validation/checks/kinds.hpp"

namespace haff::validation {

const std::vector<CheckKind>& check_kinds() {
  static const std::vector<CheckKind> kinds = [] {
    using namespace checks;
    std::vector<CheckKind> all;
    for (auto family : {equilibrium_kinds, cooling_kinds, viscoelastic_kinds, rough_kinds, vacf_kinds, heated_kinds,
                        instability_kinds, structure_kinds, mixture_kinds})
      for (auto& kind : family()) all.push_back(std::move(kind));
    return all;
  }();
  return kinds;
}

}  // namespace haff::validation
