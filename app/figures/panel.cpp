#include "app/figures/panel.h"

#include "app/figures/figure_cameras.h"
#include "app/figures/figure_style.h"

namespace dk {

PanelView objectView(const ObjectDisplay& d, render::Mesh object, bool opposite) {
  PanelView view;
  view.scene.meshes.push_back(std::move(object));
  view.camera = opposite ? oppositeCamera(d) : objectCamera(d);
  view.fit_points = d.fit_points;
  return view;
}

PanelView plainObjectView(const ObjectDisplay& d) {
  render::Mesh mesh = d.mesh;
  mesh.color = objectColor();
  return objectView(d, std::move(mesh));
}

render::Mesh coloredObject(const ObjectDisplay& d, const render::Colors& face_colors) {
  render::Mesh mesh = d.mesh;
  mesh.face_colors = face_colors;
  return mesh;
}

std::vector<SceneLabel> labelsFacing(const std::vector<SurfaceLabel>& labels,
                                     const render::Camera& camera) {
  const Eigen::Vector3d to_eye = -camera.direction();
  std::vector<SceneLabel> facing;
  for (const SurfaceLabel& label : labels)
    if (label.normal.dot(to_eye) >= 0.3) facing.push_back(label.label);
  return facing;
}

}  // namespace dk
