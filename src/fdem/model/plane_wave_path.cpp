#include "fdem/model/plane_wave_path.hpp"

#include <numbers>

#include "fdem/model/model_builder.hpp"

namespace fdem {

std::optional<PlaneWavePath> plane_wave_path(const Case& c, std::size_t sensor) {
  if (c.excitation.empty() || !c.analysis.fundamental || !c.geometry.mesh.empty()) return {};
  const ExcitationSpec& e = c.excitation[0];
  if (e.box) return {};
  const bool vertical = e.boundary == "bottom" || e.boundary == "top";
  const bool horizontal = e.boundary == "left" || e.boundary == "right";
  if (!vertical && !horizontal) return {};
  const char along = vertical ? 'y' : 'x';
  if (!(e.component.size() == 1 && e.component[0] == along) && e.component != "normal") return {};
  const auto& p = c.sensors[sensor].position;
  const GeometrySpec& g = c.geometry;
  const double distance = e.boundary == "bottom" ? p[1]
                          : e.boundary == "top"  ? g.height - p[1]
                          : e.boundary == "left" ? p[0]
                                                 : g.width - p[0];
  const double cp = elastic_constants(material_of(c.material)).p_wave_speed();
  return PlaneWavePath{along, 2.0 * std::numbers::pi * *c.analysis.fundamental / cp, distance};
}

}  // namespace fdem
