#include "app/report/object_turntable.h"

#include "app/figures/turntable.h"
#include "core/util/errors.h"

namespace dk {

namespace {

TurntableOptions turntableOptions(const ObjectTurntableOptions& o, const std::string& up_axis) {
  TurntableOptions t;
  t.frames = o.frames;
  t.size = o.size;
  t.layers = o.layers;
  t.up_axis = up_axis;
  t.quiet = true;  // many objects, maybe in parallel: the report logs per object instead
  return t;
}

}  // namespace

void validate(const ObjectTurntableOptions& o) {
  if (o.frames < 0) throw OptionError("turntable.frames", "must be >= 0 (0: no turntable)");
  if (o.frames == 0) return;
  // Its OptionErrors name the turntable's fields, which the report binds to --turntable-*.
  validate(turntableOptions(o, "z"));
}

void writeObjectTurntable(const Analysis& analysis, const ObjectTurntableOptions& o,
                          const std::string& up_axis, FigureRenderer& renderer,
                          const std::filesystem::path& dir) {
  if (o.frames == 0) return;
  writeTurntable(analysis, turntableOptions(o, up_axis), renderer, dir);
}

}  // namespace dk
