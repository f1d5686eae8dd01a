#include "geometry/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/parallel.hpp"

namespace ritstar {

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::size_t geometries = 0;
  bool committed = false;
  // Per geometry, its Embree-owned buffers (valid while the scene lives), for the point queries'
  // exact triangle distances.
  std::vector<const float*> vertex_buffers;
  std::vector<const unsigned*> index_buffers;
};

namespace {

struct Hit {
  unsigned geometry;
  float t;
};

// Embree's context filter receives the context pointer: ours extends it with a hit list.
struct CollectingContext {
  RTCIntersectContext context;
  std::vector<Hit>* hits;
};

void collect_all_hits(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<CollectingContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    ctx->hits->push_back(Hit{RTCHitN_geomID(args->hit, args->N, i), RTCRayN_tfar(args->ray, args->N, i)});
    args->valid[i] = 0;  // reject, so traversal reports every crossing
  }
}

void init_ray(RTCRay& ray, const std::array<double, 3>& origin, const std::array<double, 3>& direction, float tfar) {
  ray.org_x = static_cast<float>(origin[0]);
  ray.org_y = static_cast<float>(origin[1]);
  ray.org_z = static_cast<float>(origin[2]);
  ray.dir_x = static_cast<float>(direction[0]);
  ray.dir_y = static_cast<float>(direction[1]);
  ray.dir_z = static_cast<float>(direction[2]);
  ray.tnear = 0.0f;
  ray.tfar = tfar;
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
}

using Vec3 = std::array<double, 3>;

constexpr int kWidth = EmbreeScene::kPacketWidth;

// Lanes [0, count) of a packet get the segments a[i] -> b[i] exactly as init_ray sets up a single
// segment (direction b - a in double, then rounded to float; tfar = 1), so a lane and the single
// query trace the same float ray. The idle lanes are filled with a harmless ray too: Embree
// masks them out by `valid`, but the SIMD loads still read them.
void init_packet(RTCRay16& rays, int* valid, const Vec3* a, const Vec3* b, int count) noexcept {
  for (int i = 0; i < kWidth; ++i) {
    const bool used = i < count;
    valid[i] = used ? -1 : 0;
    const Vec3 origin = used ? a[i] : Vec3{0.0, 0.0, 0.0};
    const Vec3 direction = used ? Vec3{b[i][0] - a[i][0], b[i][1] - a[i][1], b[i][2] - a[i][2]} : Vec3{1.0, 0.0, 0.0};
    rays.org_x[i] = static_cast<float>(origin[0]);
    rays.org_y[i] = static_cast<float>(origin[1]);
    rays.org_z[i] = static_cast<float>(origin[2]);
    rays.dir_x[i] = static_cast<float>(direction[0]);
    rays.dir_y[i] = static_cast<float>(direction[1]);
    rays.dir_z[i] = static_cast<float>(direction[2]);
    rays.tnear[i] = 0.0f;
    rays.tfar[i] = used ? 1.0f : 0.0f;
    rays.time[i] = 0.0f;
    rays.mask[i] = 0xFFFFFFFFu;
    rays.id[i] = 0;
    rays.flags[i] = 0;
  }
}

double dot(const Vec3& a, const Vec3& b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 sub(const Vec3& a, const Vec3& b) noexcept { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// Squared distance from p to the triangle abc: the closest point lies in one of the seven Voronoi
// regions of the triangle (three vertices, three edges, the face), told apart by the signs of
// barycentric-style dot products (the classic construction, e.g. Ericson, Real-Time Collision
// Detection, Sec. 5.1.5).
double point_triangle_distance_sq(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const auto dist_sq = [&](const Vec3& q) {
    const Vec3 d = sub(p, q);
    return dot(d, d);
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return dist_sq(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return dist_sq(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return dist_sq({a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]});
  }
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return dist_sq(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return dist_sq({a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist_sq({b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])});
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return dist_sq({a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w});
}

// State of one point query: the exact (double) centre, the best squared distance so far and, for
// a touch test, the squared radius at which the query may stop.
struct PointQueryState {
  const std::vector<const float*>* vertex_buffers;
  const std::vector<const unsigned*>* index_buffers;
  Vec3 centre;
  double best_sq;
  double stop_sq;  // negative: find the nearest triangle
  bool touched;
};

bool point_query_callback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<PointQueryState*>(args->userPtr);
  if (state->touched) return false;
  const float* v = (*state->vertex_buffers)[args->geomID];
  const unsigned* idx = (*state->index_buffers)[args->geomID] + 3 * static_cast<std::size_t>(args->primID);
  const auto vertex = [v](unsigned i) -> Vec3 { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; };
  const double d_sq = point_triangle_distance_sq(state->centre, vertex(idx[0]), vertex(idx[1]), vertex(idx[2]));
  if (state->stop_sq >= 0.0 && d_sq <= state->stop_sq) {
    state->touched = true;
    args->query->radius = 0.0f;  // nothing more to look for
    return true;
  }
  if (d_sq < state->best_sq) {
    state->best_sq = d_sq;
    // Embree culls by the float radius: round up so that no closer triangle is culled.
    args->query->radius = std::nextafter(static_cast<float>(std::sqrt(d_sq)), std::numeric_limits<float>::infinity());
    return true;
  }
  return false;
}

void run_point_query(RTCScene scene, PointQueryState& state, double radius) noexcept {
  RTCPointQuery query;
  query.x = static_cast<float>(state.centre[0]);
  query.y = static_cast<float>(state.centre[1]);
  query.z = static_cast<float>(state.centre[2]);
  query.time = 0.0f;
  // The float centre may be off by an ulp of the coordinates: widen the culling radius by a
  // margin well above that, the exact test happens in double in the callback.
  query.radius = static_cast<float>(radius) + 1e-5f * (1.0f + std::abs(query.x) + std::abs(query.y) + std::abs(query.z));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &query, &context, point_query_callback, &state);
}

}  // namespace

EmbreeScene::EmbreeScene() : impl_(std::make_unique<Impl>()) {
  // Debian's Embree runs its BVH builds on oneTBB. In the std::thread build (the
  // ThreadSanitizer build, core/model/parallel.hpp) the device gets one thread, so no
  // uninstrumented TBB worker thread takes part and TSan sees every thread that touches our data.
  const bool one_thread = std::string_view(parallel_backend()) == "threads";
  impl_->device = rtcNewDevice(one_thread ? "threads=1" : nullptr);
  if (impl_->device == nullptr) throw std::runtime_error("Embree: cannot create a device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

EmbreeScene::~EmbreeScene() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void EmbreeScene::add_mesh(const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    throw std::runtime_error("Embree: cannot allocate geometry buffers");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.vertices[i][k];
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh.triangles[i][k];
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(impl_->scene, geometry);
  if (impl_->vertex_buffers.size() <= id) {
    impl_->vertex_buffers.resize(id + 1, nullptr);
    impl_->index_buffers.resize(id + 1, nullptr);
  }
  impl_->vertex_buffers[id] = vertices;
  impl_->index_buffers[id] = indices;
  rtcReleaseGeometry(geometry);
  ++impl_->geometries;
  impl_->committed = false;
}

void EmbreeScene::commit() {
  rtcCommitScene(impl_->scene);
  impl_->committed = true;
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw std::runtime_error("Embree: scene commit failed");
}

std::size_t EmbreeScene::geometry_count() const noexcept { return impl_->geometries; }

double EmbreeScene::first_hit(const std::array<double, 3>& a, const std::array<double, 3>& b) const noexcept {
  if (impl_->geometries == 0) return -1.0;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit;
  init_ray(rayhit.ray, a, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, 1.0f);
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return -1.0;
  return rayhit.ray.tfar;
}

bool EmbreeScene::segment_blocked(const std::array<double, 3>& a, const std::array<double, 3>& b) const noexcept {
  if (impl_->geometries == 0) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  init_ray(ray, a, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, 1.0f);
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar < 0.0f;
}

namespace {

// Traces the segments a[i] -> b[i] as packets of kWidth rays: with kFirstHit, intersection
// packets writing each first-hit parameter (or -1) to out; without, occlusion packets writing
// whether each segment is blocked.
template <bool kFirstHit, class Out>
void trace_packets(RTCScene scene, const Vec3* a, const Vec3* b, int count, Out* out) noexcept {
  for (int first = 0; first < count; first += kWidth) {
    const int lanes = std::min(kWidth, count - first);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    alignas(64) int valid[kWidth];
    if constexpr (kFirstHit) {
      RTCRayHit16 packet;
      init_packet(packet.ray, valid, a + first, b + first, lanes);
      for (int i = 0; i < kWidth; ++i) {
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &packet);
      for (int i = 0; i < lanes; ++i)
        out[first + i] = packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? -1.0 : packet.ray.tfar[i];
    } else {
      RTCRay16 packet;
      init_packet(packet, valid, a + first, b + first, lanes);
      rtcOccluded16(valid, scene, &context, &packet);
      for (int i = 0; i < lanes; ++i) out[first + i] = packet.tfar[i] < 0.0f;
    }
  }
}

}  // namespace

void EmbreeScene::first_hits(const std::array<double, 3>* a, const std::array<double, 3>* b, int count,
                             double* out) const noexcept {
  if (impl_->geometries == 0)
    std::fill(out, out + std::max(count, 0), -1.0);
  else
    trace_packets<true>(impl_->scene, a, b, count, out);
}

void EmbreeScene::segments_blocked(const std::array<double, 3>* a, const std::array<double, 3>* b, int count,
                                   bool* out) const noexcept {
  if (impl_->geometries == 0)
    std::fill(out, out + std::max(count, 0), false);
  else
    trace_packets<false>(impl_->scene, a, b, count, out);
}

bool EmbreeScene::sphere_touches(const std::array<double, 3>& centre, double radius) const noexcept {
  if (impl_->geometries == 0) return false;
  PointQueryState state{&impl_->vertex_buffers, &impl_->index_buffers, centre, std::numeric_limits<double>::infinity(), radius * radius, false};
  run_point_query(impl_->scene, state, radius);
  return state.touched;
}

double EmbreeScene::surface_distance(const std::array<double, 3>& p, double max_distance) const noexcept {
  if (impl_->geometries == 0) return max_distance;
  PointQueryState state{&impl_->vertex_buffers, &impl_->index_buffers, p, max_distance * max_distance, -1.0, false};
  run_point_query(impl_->scene, state, max_distance);
  return std::min(max_distance, std::sqrt(state.best_sq));
}

bool EmbreeScene::inside(const std::array<double, 3>& p) const noexcept {
  if (impl_->geometries == 0) return false;
  thread_local std::vector<Hit> hits;
  hits.clear();
  CollectingContext ctx;
  rtcInitIntersectContext(&ctx.context);
  ctx.context.filter = collect_all_hits;
  ctx.hits = &hits;
  RTCRayHit rayhit;
  // A direction with no simple relation to the axes, so that rays from sample points almost never
  // graze an edge of an axis-aligned box.
  init_ray(rayhit.ray, p, {0.5377368, 0.3320564, 0.7748618}, std::numeric_limits<float>::infinity());
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx.context, &rayhit);
  // A crossing through an edge shared by two triangles may be reported twice: merge hits of one
  // geometry at (nearly) the same distance before counting parity.
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) {
    return x.geometry < y.geometry || (x.geometry == y.geometry && x.t < y.t);
  });
  std::size_t i = 0;
  while (i < hits.size()) {
    const unsigned geometry = hits[i].geometry;
    int crossings = 0;
    float last = -1.0f;
    for (; i < hits.size() && hits[i].geometry == geometry; ++i) {
      if (crossings == 0 || hits[i].t - last > 1e-6f * std::max(1.0f, std::abs(last))) ++crossings;
      last = hits[i].t;
    }
    if (crossings % 2 == 1) return true;
  }
  return false;
}

}  // namespace ritstar
