#include "app/object_turntable.h"

#include "core/errors.h"

// The turntable lands on its own branch; until it is merged a report has no video.
#if __has_include("app/turntable.h")
#include "app/turntable.h"
#define DKGRASP_HAS_TURNTABLE 1
#else
#define DKGRASP_HAS_TURNTABLE 0
#endif

namespace dk {

#if DKGRASP_HAS_TURNTABLE
namespace {
TurntableOptions turntableOptions(const ObjectTurntableOptions& o) {
  TurntableOptions t;
  t.frames = o.frames;
  t.size = o.size;
  t.layers = o.layers;
  t.quiet = true;  // many objects, maybe in parallel: the report logs per object instead
  return t;
}
}  // namespace
#endif

void validate(const ObjectTurntableOptions& o) {
  if (o.frames < 0) throw UsageError("--turntable-frames must be >= 0 (0: no turntable)");
#if DKGRASP_HAS_TURNTABLE
  if (o.frames > 0) validate(turntableOptions(o));
#endif
}

bool turntableAvailable() { return DKGRASP_HAS_TURNTABLE != 0; }

void writeObjectTurntable(const Analysis& analysis, const ObjectTurntableOptions& o,
                          FigureRenderer& renderer, const std::filesystem::path& dir) {
  if (o.frames == 0) return;
#if DKGRASP_HAS_TURNTABLE
  writeTurntable(analysis, turntableOptions(o), renderer, dir);
#else
  (void)analysis;
  (void)renderer;
  (void)dir;
#endif
}

}  // namespace dk
