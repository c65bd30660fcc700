#include "core/mesh/surface_query.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace dk {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Voronoi-region walk: vertex regions, then edge regions, else the face interior.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct SurfaceQuery::Impl {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> face_normals;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

struct PointQueryState {
  const TriangleMesh* mesh;
  const std::vector<Eigen::Vector3d>* face_normals;
  Eigen::Vector3d query;
  ClosestPoint best;
  double best_distance = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d* preferred_normal = nullptr;  // tie-break among equally near faces
};

constexpr double kTieDistance = 1e-12;

// Embree reports failures, out of memory above all, through the device's error code instead of
// throwing: a scene whose build failed crashes the first query (regression: the 4-million-
// triangle sphere with 1 GB of address space, SurfaceQueryTest.OutOfMemoryIsBadAlloc).
void checkEmbree(RTCDevice device, const char* doing) {
  const RTCError error = rtcGetDeviceError(device);
  if (error == RTC_ERROR_NONE) return;
  if (error == RTC_ERROR_OUT_OF_MEMORY) throw std::bad_alloc();
  throw std::runtime_error(std::string("SurfaceQuery: Embree failed ") + doing + " (error " +
                           std::to_string(static_cast<int>(error)) + ")");
}

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<PointQueryState*>(args->userPtr);
  const TriangleMesh& mesh = *state->mesh;
  const int t = static_cast<int>(args->primID);
  const auto tri = mesh.triangles.row(t);
  const Eigen::Vector3d a = mesh.vertices.row(tri(0)), b = mesh.vertices.row(tri(1)),
                        c = mesh.vertices.row(tri(2));
  const Eigen::Vector3d x = closestPointOnTriangle(state->query, a, b, c);
  const double d = (x - state->query).norm();
  // The answer must not depend on traversal order: among equally near triangles prefer the
  // normal closest to the preferred one, then the lowest triangle index.
  bool better;
  if (state->best.triangle < 0 || d < state->best_distance - kTieDistance) {
    better = true;
  } else if (d > state->best_distance + kTieDistance) {
    better = false;
  } else if (state->preferred_normal) {
    const double mine = (*state->face_normals)[t].dot(*state->preferred_normal);
    const double theirs =
        (*state->face_normals)[state->best.triangle].dot(*state->preferred_normal);
    better = mine > theirs || (mine == theirs && t < state->best.triangle);
  } else {
    better = t < state->best.triangle;
  }
  if (!better) return false;
  state->best_distance = std::min(d, state->best_distance);
  state->best.point = x;
  state->best.triangle = t;
  // Shrink Embree's search sphere, padded so float rounding never culls an equal candidate.
  const float r = static_cast<float>(state->best_distance + kTieDistance);
  args->query->radius = std::nextafter(r * 1.0001f + 1e-7f, std::numeric_limits<float>::max());
  return true;
}

}  // namespace

SurfaceQuery::SurfaceQuery(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.triangleCount() == 0) throw std::invalid_argument("SurfaceQuery: mesh has no triangles");
  impl_->mesh = mesh;
  const int nt = mesh.triangleCount();
  impl_->face_normals.resize(nt);
  for (int t = 0; t < nt; ++t) {
    const auto tri = mesh.triangles.row(t);
    const Eigen::Vector3d a = mesh.vertices.row(tri(0)), b = mesh.vertices.row(tri(1)),
                          c = mesh.vertices.row(tri(2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    impl_->face_normals[t] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }

  // One thread for the build keeps the BVH (and so the tie order of queries) reproducible and
  // avoids competing with the caller's own OpenMP threads.
  impl_->device = rtcNewDevice("threads=1,verbose=0");
  if (!impl_->device) {
    checkEmbree(nullptr, "to create a device");  // the error of this thread
    throw std::runtime_error("SurfaceQuery: cannot create an Embree device");
  }
  RTCDevice device = impl_->device;
  impl_->scene = rtcNewScene(device);
  checkEmbree(device, "to create a scene");
  // Medium, not high: on the 70k-triangle open bunny the high-quality (spatial split) build
  // took 110-140 ms of an L = 3 analysis and the medium one 25-55 ms, while the fit's queries
  // ran no slower and every answer stayed the same (queries do not depend on the tree).
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  const std::unique_ptr<RTCGeometryTy, void (*)(RTCGeometry)> geometry(
      rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE), &rtcReleaseGeometry);
  checkEmbree(device, "to create a geometry");
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                              3 * sizeof(float), mesh.vertexCount()));
  checkEmbree(device, "to allocate the vertices");
  for (int v = 0; v < mesh.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) vertices[3 * v + k] = static_cast<float>(mesh.vertices(v, k));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
  checkEmbree(device, "to allocate the triangles");
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) indices[3 * t + k] = static_cast<unsigned>(mesh.triangles(t, k));
  rtcCommitGeometry(geometry.get());
  rtcAttachGeometry(impl_->scene, geometry.get());
  rtcCommitScene(impl_->scene);
  checkEmbree(device, "to build the BVH");
}

SurfaceQuery::~SurfaceQuery() = default;
SurfaceQuery::SurfaceQuery(SurfaceQuery&&) noexcept = default;
SurfaceQuery& SurfaceQuery::operator=(SurfaceQuery&&) noexcept = default;

const TriangleMesh& SurfaceQuery::mesh() const { return impl_->mesh; }

ClosestPoint SurfaceQuery::closestPoint(const Eigen::Vector3d& p) const {
  return closestPointImpl(p, nullptr);
}

ClosestPoint SurfaceQuery::closestPoint(const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& normal) const {
  return closestPointImpl(p, &normal);
}

ClosestPoint SurfaceQuery::closestPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& normal,
                                        double radius) const {
  if (radius >= 0.0 && radius < std::numeric_limits<double>::infinity()) {
    // A sphere that holds the answer culls almost all of the BVH; the answer is the same as
    // the unbounded query's (every triangle within the radius is still visited).
    const ClosestPoint bounded = closestPointImpl(p, &normal, radius);
    if (bounded.triangle >= 0 && bounded.distance <= radius) return bounded;
  }
  return closestPointImpl(p, &normal);
}

ClosestPoint SurfaceQuery::closestPointImpl(const Eigen::Vector3d& p, const Eigen::Vector3d* normal,
                                            double radius) const {
  PointQueryState state{&impl_->mesh, &impl_->face_normals, p, {}};
  state.preferred_normal = normal;
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.f;
  const bool bounded = radius < std::numeric_limits<double>::infinity();
  // Padded as in the callback, so that float rounding never culls a triangle within radius.
  query.radius = bounded
                     ? std::nextafter(static_cast<float>(radius + kTieDistance) * 1.0001f + 1e-7f,
                                      std::numeric_limits<float>::max())
                     : std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &query, &context, closestPointCallback, &state);
  if (state.best.triangle < 0 && !bounded) {
    // Cannot happen for a finite query on a non-empty mesh; fall back to brute force rather
    // than return nonsense if Embree culled everything (e.g. a NaN query).
    for (int t = 0; t < impl_->mesh.triangleCount(); ++t) {
      RTCPointQueryFunctionArguments args{};
      RTCPointQuery q = query;
      args.query = &q;
      args.userPtr = &state;
      args.primID = static_cast<unsigned>(t);
      closestPointCallback(&args);
    }
  }
  state.best.distance = (state.best.point - p).norm();
  if (state.best.triangle >= 0) state.best.normal = impl_->face_normals[state.best.triangle];
  return state.best;
}

RayHit SurfaceQuery::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double t_min, double t_max) const {
  RayHit result;
  const double len = direction.norm();
  if (!(len > 0.0)) return result;
  const Eigen::Vector3d dir = direction / len;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(dir.x());
  rh.ray.dir_y = static_cast<float>(dir.y());
  rh.ray.dir_z = static_cast<float>(dir.z());
  rh.ray.tnear = static_cast<float>(t_min);
  rh.ray.tfar = static_cast<float>(std::min(t_max, 1e30));
  rh.ray.time = 0.f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return result;

  // Recompute the hit in double on the hit triangle (the plane intersection), so points on
  // faces stay on them to double precision.
  const int t = static_cast<int>(rh.hit.primID);
  const auto tri = impl_->mesh.triangles.row(t);
  const Eigen::Vector3d a = impl_->mesh.vertices.row(tri(0));
  const Eigen::Vector3d& n = impl_->face_normals[t];
  const double denom = n.dot(dir);
  double th = rh.ray.tfar;
  if (std::abs(denom) > 1e-12) th = n.dot(a - origin) / denom;
  result.hit = true;
  result.t = th;
  result.point = origin + th * dir;
  result.normal = n;
  result.triangle = t;
  return result;
}

}  // namespace dk
