#include "app/figures/panel.h"

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"

namespace dk {

PanelView plainObjectView(const ObjectDisplay& d) {
  PanelView view;
  render::Mesh mesh = d.mesh;
  mesh.color = objectColor();
  view.scene.meshes.push_back(std::move(mesh));
  view.camera = objectCamera(d);
  view.fit_points = d.fit_points;
  return view;
}

render::Mesh coloredObject(const ObjectDisplay& d, const render::Colors& face_colors) {
  render::Mesh mesh = d.mesh;
  mesh.face_colors = face_colors;
  return mesh;
}

}  // namespace dk
