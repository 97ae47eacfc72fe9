#include "sim/render/renderer.hpp"

#include "sim/render/render_triangles.hpp"
#include "sim/render/view_pool.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace armsight::sim {
namespace {

// Colour code of (object, triangle): triangle in R, G, B (24 bits), object + 1 in A. 0 = none.
constexpr std::uint32_t kMaxTriangles = 1u << 24;
constexpr size_t kMaxObjects = 255;

// The OpenGL projection for pinhole intrinsics, with pixel centres at integer (u, v) and image
// row 0 at the top; eye coordinates are the optical frame flipped to OpenGL's (y up, z back).
void LoadProjection(const CameraIntrinsics& K, double n, double f) {
  const double W = K.width, H = K.height;
  // Column-major 4x4. x_ndc = 2(u + 0.5)/W - 1 with u = fx X/Z + cx, and likewise for y with
  // window row H - v - 0.5 (see docs in renderer.hpp); eye = (X, -Y, -Z).
  const double m[16] = {2 * K.fx / W,
                        0,
                        0,
                        0,
                        0,
                        2 * K.fy / H,
                        0,
                        0,
                        (W - 2 * (K.cx + 0.5)) / W,
                        -(H - 2 * (K.cy + 0.5)) / H,
                        -(f + n) / (f - n),
                        -1,
                        0,
                        0,
                        -2 * f * n / (f - n),
                        0};
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(m);
}

using detail::Hit;
using detail::IntersectSeen;
using detail::Tri;
using detail::TriCache;
using detail::TriGrid;
using detail::ViewPool;

}  // namespace

struct Renderer::Impl {
  // One context per image size, all sharing the first's display lists: a camera's views
  // alternate between sizes (super-sampled exposure, output truth), and a context resized is a
  // context whose colour and depth buffers are allocated (and page-faulted) again.
  struct Surface {
    OSMesaContext ctx = nullptr;
    std::vector<std::uint32_t> buffer;  // RGBA8, what OSMesa draws into
    int width = 0, height = 0;
    std::uint64_t used = 0;
  };
  static constexpr size_t kMaxSurfaces = 4;
  std::vector<Surface> surfaces;
  Surface* current = nullptr;
  std::uint64_t uses = 0;
  std::vector<std::uint32_t>& buffer() { return current->buffer; }
  // Display list per object slot, rebuilt when the mesh at that slot changes.
  struct Cached {
    const Mesh* mesh = nullptr;
    GLuint list = 0;
  };
  std::vector<Cached> lists;
  std::vector<std::vector<Eigen::Vector3d>> vertices;  // per object, camera frame (reused)
  std::vector<TriCache> triangles;                     // per object, camera frame (reused)
  std::vector<TriGrid> grids;                          // per object, built when a ray needs it
  std::uint32_t render = 0;                            // stamps the triangles filled this render
  std::vector<int> span_lo, span_hi;                   // per buffer row: the drawn columns (reused)
  std::vector<Eigen::Vector2i> lookup_rows;            // distorted: per output row, its lookup rows
  std::uint64_t map_version = 0,
                lookup_map = 0;  // undistort maps built; the one lookup_rows is for
  // Undistorted normalised coordinates of every output pixel, for the last distorted intrinsics.
  CameraIntrinsics map_K;
  std::vector<Eigen::Vector2d> undistorted;
  ViewPool views;  // the views handed back (Renderer::Recycle)
  const std::vector<Eigen::Vector2d>& UndistortMap(const CameraIntrinsics& K) {
    const auto same = [](const CameraIntrinsics& a, const CameraIntrinsics& b) {
      return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
             a.cx == b.cx && a.cy == b.cy && a.distortion.k1 == b.distortion.k1 &&
             a.distortion.k2 == b.distortion.k2 && a.distortion.k3 == b.distortion.k3 &&
             a.distortion.p1 == b.distortion.p1 && a.distortion.p2 == b.distortion.p2;
    };
    if (undistorted.empty() || !same(K, map_K)) {
      map_K = K;
      ++map_version;
      undistorted.resize(static_cast<size_t>(K.width) * K.height);
      for (int v = 0; v < K.height; ++v) {
        for (int u = 0; u < K.width; ++u) {
          undistorted[static_cast<size_t>(v) * K.width + u] =
              Undistort(K.distortion, {(u - K.cx) / K.fx, (v - K.cy) / K.fy});
        }
      }
    }
    return undistorted;
  }

  Impl() {
    surfaces.reserve(kMaxSurfaces);
    surfaces.emplace_back();
    surfaces.front().ctx = Create(nullptr);  // sized at the first render
  }
  ~Impl() {
    for (size_t i = surfaces.size(); i-- > 0;) {  // the list owner last
      if (surfaces[i].ctx) OSMesaDestroyContext(surfaces[i].ctx);
    }
  }
  static OSMesaContext Create(OSMesaContext share) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, share);
    if (ctx == nullptr) throw std::runtime_error("OSMesa: cannot create an off-screen context");
    return ctx;
  }

  void MakeCurrent(int w, int h) {
    Surface* s = nullptr;
    for (Surface& c : surfaces) {
      if (c.width == w && c.height == h) s = &c;
    }
    if (s == nullptr && surfaces.front().width == 0) s = &surfaces.front();  // the first render
    if (s == nullptr) {
      if (surfaces.size() ==
          kMaxSurfaces) {  // the least recently used, never the first (it owns the lists)
        s = &*std::min_element(surfaces.begin() + 1, surfaces.end(),
                               [](const Surface& a, const Surface& b) { return a.used < b.used; });
        OSMesaDestroyContext(s->ctx);
        *s = Surface{};
      } else {
        surfaces.emplace_back();
        s = &surfaces.back();
      }
      s->ctx = Create(surfaces.front().ctx);
    }
    if (s->width != w || s->height != h) {
      s->buffer.assign(static_cast<size_t>(w) * h, 0);
      s->width = w;
      s->height = h;
    }
    s->used = ++uses;
    current = s;
    if (!OSMesaMakeCurrent(s->ctx, s->buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // buffer row 0 = image row 0 (top)
  }

  GLuint ListFor(size_t slot, const Mesh& mesh) {
    if (lists.size() <= slot) lists.resize(slot + 1);
    Cached& c = lists[slot];
    if (c.mesh == &mesh && c.list != 0) return c.list;
    if (c.list != 0) glDeleteLists(c.list, 1);
    c.mesh = &mesh;
    c.list = glGenLists(1);
    glNewList(c.list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    const GLubyte object = static_cast<GLubyte>(slot + 1);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      glColor4ub(static_cast<GLubyte>(t & 0xff), static_cast<GLubyte>((t >> 8) & 0xff),
                 static_cast<GLubyte>((t >> 16) & 0xff), object);
      for (int k = 0; k < 3; ++k) glVertex3dv(mesh.vertices[mesh.triangles[t][k]].data());
    }
    glEnd();
    glEndList();
    return c.list;
  }

  // ---- Render's steps (Renderer::Render) ----

  /// Draws every object's triangles with their colour codes (object, triangle) into a surface
  /// of R's size: the rasteriser's answer to which triangle each pixel centre sees.
  void Rasterise(const Scene& scene, const CameraIntrinsics& R,
                 const Eigen::Isometry3d& T_camera_world, double near_m, double far_m) {
    MakeCurrent(R.width, R.height);
    glViewport(0, 0, R.width, R.height);
    glDisable(GL_LIGHTING);
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    LoadProjection(R, near_m, far_m);
    glMatrixMode(GL_MODELVIEW);
    Eigen::Matrix4d gl_from_optical = Eigen::Matrix4d::Identity();
    gl_from_optical(1, 1) = -1;
    gl_from_optical(2, 2) = -1;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      if (!o.mesh || o.mesh->empty()) continue;
      const GLuint list = ListFor(i, *o.mesh);
      const Eigen::Matrix4d mv = gl_from_optical * (T_camera_world * o.T_world_object).matrix();
      glLoadMatrixd(mv.data());
      glCallList(list);
    }
    glFinish();
  }

  /// Every vertex in the camera frame once per render (not three per pixel), and a new stamp
  /// for the triangles and grids filled from them; returns the stamp.
  std::uint32_t PrepareTriangles(const Scene& scene, const Eigen::Isometry3d& T_camera_world) {
    vertices.resize(scene.objects.size());
    triangles.resize(scene.objects.size());
    grids.resize(scene.objects.size());
    if (++render == 0) {  // the stamp wrapped: forget every triangle
      for (TriCache& c : triangles) std::fill(c.stamp.begin(), c.stamp.end(), 0u);
      for (TriGrid& g : grids) g.render = 0;
      render = 1;
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      vertices[i].clear();
      if (!o.mesh) continue;
      const Eigen::Isometry3d T_camera_object = T_camera_world * o.T_world_object;
      vertices[i].reserve(o.mesh->vertices.size());
      for (const Eigen::Vector3d& v : o.mesh->vertices) vertices[i].push_back(T_camera_object * v);
    }
    return render;
  }

  /// Distorted: per output row, the lookup rows its pixels fall on (as Render's loop computes
  /// them); R follows from K, so it is kept while the undistort map is.
  void UpdateLookupRows(const CameraIntrinsics& K, const CameraIntrinsics& R,
                        const std::vector<Eigen::Vector2d>& map) {
    if (lookup_map == map_version) return;
    lookup_map = map_version;
    lookup_rows.resize(static_cast<size_t>(K.height));
    for (int v = 0; v < K.height; ++v) {
      Eigen::Vector2i rows(R.height, -1);
      for (int u = 0; u < K.width; ++u) {
        const int rv = static_cast<int>(
            std::lround(R.fy * map[static_cast<size_t>(v) * K.width + u].y() + R.cy));
        rows[0] = std::min(rows[0], rv);
        rows[1] = std::max(rows[1], rv);
      }
      lookup_rows[static_cast<size_t>(v)] = rows;
    }
  }

  /// The drawn span of every buffer row (first and last column with a triangle; lo > hi when the
  /// row is empty): a pixel whose 3x3 lookup neighbourhood lies outside the spans of its three
  /// rows sees nothing, and most of the image is such pixels.
  void MeasureSpans(int width, int height) {
    span_lo.assign(static_cast<size_t>(height), width);
    span_hi.assign(static_cast<size_t>(height), -1);
    for (int y = 0; y < height; ++y) {
      const std::uint32_t* row = buffer().data() + static_cast<size_t>(y) * width;
      int lo = 0, hi = width - 1;
      while (lo < width && row[lo] == 0) ++lo;
      if (lo == width) continue;
      while (row[hi] == 0) --hi;
      span_lo[static_cast<size_t>(y)] = lo;
      span_hi[static_cast<size_t>(y)] = hi;
    }
  }

  /// Columns [lo - 1, hi + 1] of the union of rows y - 1 .. y + 1: where a pixel may see something.
  void Reach(int y, int width, int height, int& lo, int& hi) const {
    lo = width;
    hi = -1;
    for (int r = std::max(y - 1, 0); r <= std::min(y + 1, height - 1); ++r) {
      lo = std::min(lo, span_lo[static_cast<size_t>(r)]);
      hi = std::max(hi, span_hi[static_cast<size_t>(r)]);
    }
    --lo;
    ++hi;
  }

  /// Whether any of the lookup rows an output row reaches (distorted) has anything drawn.
  bool RowReachesDrawn(int v, int height) const {
    const Eigen::Vector2i& rows = lookup_rows[static_cast<size_t>(v)];
    bool any = false;
    for (int r = std::max(rows[0] - 1, 0); r <= std::min(rows[1] + 1, height - 1) && !any; ++r) {
      any = span_lo[static_cast<size_t>(r)] <= span_hi[static_cast<size_t>(r)];
    }
    return any;
  }

  /// Whether anything is drawn in the 3x3 lookup neighbourhood of (ru, rv).
  bool DrawnAround(int ru, int rv, int width, int height) {
    bool any = false;
    for (int y = std::max(rv - 1, 0); y <= std::min(rv + 1, height - 1) && !any; ++y) {
      const std::uint32_t* row = buffer().data() + static_cast<size_t>(y) * width;
      for (int x = std::max(ru - 1, 0); x <= std::min(ru + 1, width - 1); ++x) any |= row[x] != 0;
    }
    return any;
  }

  /// Pinhole: the triangle the rasteriser saw at this very pixel centre (checked against the
  /// exact ray). Distorted: the lookup pixel's ray differs slightly from this pixel's, so the
  /// nearest of the triangles seen in the 3x3 lookup neighbourhood that the ray hits.
  Hit NeighbourhoodHit(const Scene& scene, const CameraIntrinsics& R, int ru, int rv,
                       const Eigen::Vector3d& ray, bool distorted, double tol_rad) {
    Hit best;
    bool uniform = !distorted;  // pinhole: only the centre matters
    if (distorted && ru > 0 && rv > 0 && ru + 1 < R.width && rv + 1 < R.height) {
      // Inside one triangle's footprint (the common case) the nearest hit is that triangle.
      const std::uint32_t* row = buffer().data() + static_cast<size_t>(rv) * R.width + ru;
      const std::uint32_t c = row[0];
      uniform = c != 0 && row[-1] == c && row[1] == c && row[-R.width] == c && row[R.width] == c &&
                row[-R.width - 1] == c && row[-R.width + 1] == c && row[R.width - 1] == c &&
                row[R.width + 1] == c;
    }
    for (int dv = 0; dv <= 2 && !best.exact_centre; ++dv) {
      for (int du = 0; du <= 2; ++du) {
        // Centre first (0,0 -> offset 0), then the neighbours.
        const int ou = (du == 0 ? 0 : du == 1 ? -1 : 1), ov = (dv == 0 ? 0 : dv == 1 ? -1 : 1);
        const int x = ru + ou, y = rv + ov;
        if (x < 0 || y < 0 || x >= R.width || y >= R.height) continue;
        const std::uint32_t code = buffer()[static_cast<size_t>(y) * R.width + x];
        const std::uint32_t object = code >> 24;
        if (object == 0) continue;
        const SceneObject& so = scene.objects[object - 1];
        const Tri& T =
            triangles[object - 1].Get(*so.mesh, vertices[object - 1], code & 0xffffff, render);
        const Hit h = IntersectSeen(so, T, ray, tol_rad);
        if (!h.inside || !(h.z > 0)) continue;
        if (ou == 0 && ov == 0 && uniform) {  // the rasteriser's own answer
          best = h;
          best.exact_centre = true;
          break;
        }
        if (!best.inside || h.z < best.z) best = h;
      }
    }
    return best;
  }

  /// When no neighbour's triangle holds the ray (thin facets can slip between the lookup
  /// pixels' centres): the ray cast against the meshes of the objects seen around (ru, rv).
  Hit CastAround(const Scene& scene, const CameraIntrinsics& R, int ru, int rv,
                 const Eigen::Vector2d& xy, const Eigen::Vector3d& ray) {
    Hit best;
    std::uint32_t tried[9];
    int n_tried = 0;
    for (int y = rv - 1; y <= rv + 1; ++y) {
      for (int x = ru - 1; x <= ru + 1; ++x) {
        if (x < 0 || y < 0 || x >= R.width || y >= R.height) continue;
        const std::uint32_t object = buffer()[static_cast<size_t>(y) * R.width + x] >> 24;
        if (object == 0 || std::find(tried, tried + n_tried, object) != tried + n_tried) continue;
        tried[n_tried++] = object;
        const SceneObject& so = scene.objects[object - 1];
        TriGrid& grid = grids[object - 1];
        if (grid.render != render) grid.Build(*so.mesh, vertices[object - 1], R, render);
        for (std::uint32_t t : grid.Candidates(xy.x(), xy.y())) {
          const Hit h = IntersectSeen(
              so, triangles[object - 1].Get(*so.mesh, vertices[object - 1], t, render), ray, 0.0);
          if (h.inside && h.z > 0 && (!best.inside || h.z < best.z)) best = h;
        }
      }
    }
    return best;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::Recycle(DepthView&& view) { impl_->views.Give(std::move(view)); }

namespace {

void CheckScene(const Scene& scene) {
  if (scene.objects.size() > kMaxObjects) {
    throw std::invalid_argument("renderer: at most " + std::to_string(kMaxObjects) +
                                " objects, got " + std::to_string(scene.objects.size()));
  }
  for (const auto& o : scene.objects) {
    if (o.mesh && o.mesh->triangles.size() >= kMaxTriangles) {
      throw std::invalid_argument("renderer: object '" + o.name + "' has more than 2^24 triangles");
    }
  }
}

/// The pinhole image the rasteriser draws: K itself, or with distortion one wide enough to cover
/// every distorted pixel's ray, at twice the resolution (each output pixel's ray is looked up in
/// it).
CameraIntrinsics LookupIntrinsics(const CameraIntrinsics& K) {
  CameraIntrinsics R = K;
  R.distortion = Distortion{};
  if (K.distortion.IsZero()) return R;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (int i = 0; i <= 64; ++i) {
    for (const auto& uv : {Eigen::Vector2d(i * (K.width - 1) / 64.0, 0),
                           Eigen::Vector2d(i * (K.width - 1) / 64.0, K.height - 1),
                           Eigen::Vector2d(0, i * (K.height - 1) / 64.0),
                           Eigen::Vector2d(K.width - 1, i * (K.height - 1) / 64.0)}) {
      const Eigen::Vector2d xy =
          Undistort(K.distortion, {(uv.x() - K.cx) / K.fx, (uv.y() - K.cy) / K.fy});
      x0 = std::min(x0, xy.x());
      x1 = std::max(x1, xy.x());
      y0 = std::min(y0, xy.y());
      y1 = std::max(y1, xy.y());
    }
  }
  // Rendered at twice the resolution, so that thin features between output rays are seen.
  R.fx = 2 * K.fx;
  R.fy = 2 * K.fy;
  R.cx = std::ceil(-x0 * R.fx) + 2;
  R.cy = std::ceil(-y0 * R.fy) + 2;
  R.width = static_cast<int>(R.cx + std::ceil(x1 * R.fx)) + 3;
  R.height = static_cast<int>(R.cy + std::ceil(y1 * R.fy)) + 3;
  return R;
}

}  // namespace

// Rasterise (which triangle each lookup pixel sees), then per output pixel the exact depth: the
// seen triangle's plane intersected with the pixel's ray.
DepthView Renderer::Render(const Scene& scene, const CameraIntrinsics& K,
                           const Eigen::Isometry3d& T_world_camera, double time, double near_m,
                           double far_m) {
  K.ValidateOrThrow();
  CheckScene(scene);
  const CameraIntrinsics R = LookupIntrinsics(K);
  const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
  impl_->Rasterise(scene, R, T_camera_world, near_m, far_m);
  impl_->PrepareTriangles(scene, T_camera_world);

  DepthView view = impl_->views.Take(K);
  view.T_world_camera = T_world_camera;
  view.time = time;
  const bool distorted = !K.distortion.IsZero();
  const std::vector<Eigen::Vector2d>* undistorted = distorted ? &impl_->UndistortMap(K) : nullptr;
  if (distorted) impl_->UpdateLookupRows(K, R, *undistorted);
  impl_->MeasureSpans(R.width, R.height);
  const double tol_rad =
      0.01 /
      std::min(R.fx, R.fy);  // a rasterised pixel centre may lie 0.01 px outside its triangle
  for (int v = 0; v < K.height; ++v) {
    int u_begin = 0, u_end = K.width;
    if (!distorted) {  // the output pixel is the lookup pixel: walk only the reachable columns
      int lo, hi;
      impl_->Reach(v, R.width, R.height, lo, hi);
      u_begin = std::max(lo, 0);
      u_end = std::min(hi + 1, K.width);
    } else if (!impl_->RowReachesDrawn(v, R.height)) {
      continue;
    }
    for (int u = u_begin; u < u_end; ++u) {
      int ru = u, rv = v;
      Eigen::Vector2d xy;
      if (distorted) {
        xy = (*undistorted)[static_cast<size_t>(v) * K.width + u];
        ru = static_cast<int>(std::lround(R.fx * xy.x() + R.cx));
        rv = static_cast<int>(std::lround(R.fy * xy.y() + R.cy));
        if (ru < 0 || rv < 0 || ru >= R.width || rv >= R.height) continue;
        int lo, hi;
        impl_->Reach(rv, R.width, R.height, lo, hi);
        if (ru < lo || ru > hi) continue;
      }
      if (!impl_->DrawnAround(ru, rv, R.width, R.height)) continue;  // nothing to hit
      if (!distorted) xy = Eigen::Vector2d((u - K.cx) / K.fx, (v - K.cy) / K.fy);
      const Eigen::Vector3d ray(xy.x(), xy.y(), 1.0);
      Hit best = impl_->NeighbourhoodHit(scene, R, ru, rv, ray, distorted, tol_rad);
      if (!best.inside) best = impl_->CastAround(scene, R, ru, rv, xy, ray);
      const double z = best.z;
      if (!(z > near_m && z < far_m) || !best.inside) continue;
      const SceneObject& o = *best.object;
      const Eigen::Vector3d n = best.normal;
      const double denom = n.dot(ray);
      const size_t k = view.Index(u, v);
      view.depth[k] = static_cast<float>(z);
      view.normal[k] = (denom > 0 ? -n : n).cast<float>();  // facing the camera
      view.label[k] = o.label;
      view.albedo[k] = o.albedo;
      Eigen::Vector2i& span = view.hit_span[static_cast<size_t>(v)];
      span.x() = std::min(span.x(), u);
      span.y() = std::max(span.y(), u + 1);
    }
  }
  return view;
}

}  // namespace armsight::sim
