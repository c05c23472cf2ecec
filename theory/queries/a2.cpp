#include "theory/queries/queries.hpp"

namespace haff::theory::queries {

nlohmann::json a2(int d, const std::vector<double>& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (double x : r)
    rows.push_back({{"r", x},
                    {"hcs_linear", a2_linear(d, x, SonineState::homogeneous_cooling)},
                    {"hcs_nonlinear", a2_nonlinear(d, x, SonineState::homogeneous_cooling)},
                    {"white_noise_linear", a2_linear(d, x, SonineState::white_noise)},
                    {"white_noise_nonlinear", a2_nonlinear(d, x, SonineState::white_noise)}});
  return {{"d", d}, {"rows", rows}};
}

}  // namespace haff::theory::queries
