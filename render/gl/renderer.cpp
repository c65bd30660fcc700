#include "render/gl/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/gl/gl_context.h"
#include "render/gl/gl_functions.h"
#include "render/gl/shader_program.h"
#include "render/scene/glyph_geometry.h"
#include "render/scene/scene_geometry.h"

namespace dk::render {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Pushes the lines and points drawn in pixels this far towards the viewer (NDC units), so a
// segment lying on a surface is not lost to depth fighting with it.
constexpr float kScreenDepthBias = 2e-4f;

// Sphere instances whose image radius is below these many pixels use coarser unit spheres: a
// few thousand small spheres would otherwise cost millions of triangles on a software rasteriser.
constexpr double kCoarseSpherePixels = 4.0;
constexpr double kMediumSpherePixels = 24.0;

// Index-buffered unit mesh with its own instance buffer, in one vertex array object.
struct InstancedMesh {
  GLuint vertex_array = 0;
  GLuint vertex_buffer = 0;
  GLuint index_buffer = 0;
  GLuint instance_buffer = 0;
  GLsizei index_count = 0;
};

const ProgramSources& programNamed(std::string_view name) {
  for (const ProgramSources& program : programSources()) {
    if (program.name == name) return program;
  }
  throw std::logic_error("renderer: no program named " + std::string(name));
}

Eigen::Matrix4f toFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

// Makes the context current before any member that issues GL calls is constructed.
GlContext& madeCurrent(GlContext& context) {
  context.makeCurrent();
  return context;
}

}  // namespace

struct Renderer::Impl {
  GlContext* context;
  const GlFunctions* gl;
  RendererOptions options;
  RenderTimings timings;

  ShaderProgram mesh_program;
  ShaderProgram glyph_program;
  ShaderProgram screen_program;

  GLuint mesh_vertex_array = 0;
  GLuint mesh_vertex_buffer = 0;
  // Unit glyph meshes: sphere (three levels of detail), cylinder, cone, box.
  std::array<InstancedMesh, 3> spheres;
  InstancedMesh cylinder;
  InstancedMesh cone;
  InstancedMesh box;
  InstancedMesh screen_quad;
  InstancedMesh screen_disc;

  // Render targets, resized on demand: multisampled colour + depth, and the single-sample
  // colour they resolve into. With one sample the first framebuffer is read directly.
  GLuint draw_framebuffer = 0;
  GLuint draw_color = 0;
  GLuint draw_depth = 0;
  GLuint resolve_framebuffer = 0;
  GLuint resolve_color = 0;
  int target_width = 0;
  int target_height = 0;
  cv::Mat readback;  // RGBA staging image, reused while the size stays
  GLint max_renderbuffer_size = 0;

  Impl(GlContext& gl_context, const RendererOptions& renderer_options)
      : context(&madeCurrent(gl_context)),
        gl(&gl_context.gl()),
        options(renderer_options),
        mesh_program(gl_context, programNamed("mesh")),
        glyph_program(gl_context, programNamed("glyph")),
        screen_program(gl_context, programNamed("screen")) {
    GLint max_samples = 0;
    gl->GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    gl->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
    if (options.samples < 1 || options.samples > max_samples) {
      throw std::invalid_argument("renderer: samples must be in [1, " +
                                  std::to_string(max_samples) + "], got " +
                                  std::to_string(options.samples));
    }
    makeMeshBuffers();
    spheres[0] = makeGlyph(unitSphereMesh(1));
    spheres[1] = makeGlyph(unitSphereMesh(2));
    spheres[2] = makeGlyph(unitSphereMesh(4));
    cylinder = makeGlyph(unitCylinderMesh(32));
    cone = makeGlyph(unitConeMesh(32));
    box = makeGlyph(unitCubeMesh());
    makeScreenMeshes();
    gl->GenFramebuffers(1, &draw_framebuffer);
    gl->GenFramebuffers(1, &resolve_framebuffer);
    gl->GenRenderbuffers(1, &draw_color);
    gl->GenRenderbuffers(1, &draw_depth);
    gl->GenRenderbuffers(1, &resolve_color);
    checkGlError(*gl, "renderer set-up");
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  ~Impl() {
    // The programs delete themselves; everything else is ours to free, in this context. A
    // destructor must not throw: if the context cannot be made current its objects die with it.
    try {
      context->makeCurrent();
    } catch (const std::exception&) {
      return;
    }
    gl->DeleteFramebuffers(1, &draw_framebuffer);
    gl->DeleteFramebuffers(1, &resolve_framebuffer);
    const GLuint renderbuffers[] = {draw_color, draw_depth, resolve_color};
    gl->DeleteRenderbuffers(3, renderbuffers);
    gl->DeleteVertexArrays(1, &mesh_vertex_array);
    gl->DeleteBuffers(1, &mesh_vertex_buffer);
    for (InstancedMesh* mesh : allInstancedMeshes()) {
      gl->DeleteVertexArrays(1, &mesh->vertex_array);
      const GLuint buffers[] = {mesh->vertex_buffer, mesh->index_buffer, mesh->instance_buffer};
      gl->DeleteBuffers(3, buffers);
    }
  }

  std::vector<InstancedMesh*> allInstancedMeshes() {
    return {&spheres[0], &spheres[1], &spheres[2],  &cylinder,
            &cone,       &box,        &screen_quad, &screen_disc};
  }

  void attribute(GLuint location, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                 size_t offset, GLuint divisor) const {
    gl->EnableVertexAttribArray(location);
    gl->VertexAttribPointer(location, size, type, normalized, stride,
                            reinterpret_cast<const void*>(offset));
    gl->VertexAttribDivisor(location, divisor);
  }

  void makeMeshBuffers() {
    gl->GenVertexArrays(1, &mesh_vertex_array);
    gl->GenBuffers(1, &mesh_vertex_buffer);
    gl->BindVertexArray(mesh_vertex_array);
    gl->BindBuffer(GL_ARRAY_BUFFER, mesh_vertex_buffer);
    const GLsizei stride = sizeof(SoupVertex);
    attribute(0, 3, GL_FLOAT, GL_FALSE, stride, offsetof(SoupVertex, position), 0);
    attribute(1, 3, GL_FLOAT, GL_FALSE, stride, offsetof(SoupVertex, normal), 0);
    attribute(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, offsetof(SoupVertex, color), 0);
    gl->BindVertexArray(0);
  }

  InstancedMesh makeInstanced(const std::vector<float>& vertices,
                              const std::vector<GLuint>& indices) {
    InstancedMesh mesh;
    gl->GenVertexArrays(1, &mesh.vertex_array);
    gl->GenBuffers(1, &mesh.vertex_buffer);
    gl->GenBuffers(1, &mesh.index_buffer);
    gl->GenBuffers(1, &mesh.instance_buffer);
    gl->BindVertexArray(mesh.vertex_array);
    gl->BindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                   vertices.data(), GL_STATIC_DRAW);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
    gl->BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                   GL_STATIC_DRAW);
    mesh.index_count = static_cast<GLsizei>(indices.size());
    return mesh;  // the vertex array stays bound for the caller to describe its attributes
  }

  InstancedMesh makeGlyph(const Mesh& unit) {
    std::vector<float> vertices;
    vertices.reserve(static_cast<size_t>(unit.vertices.rows()) * 6);
    for (Eigen::Index v = 0; v < unit.vertices.rows(); ++v) {
      for (int k = 0; k < 3; ++k) vertices.push_back(static_cast<float>(unit.vertices(v, k)));
      for (int k = 0; k < 3; ++k) vertices.push_back(static_cast<float>(unit.vertex_normals(v, k)));
    }
    std::vector<GLuint> indices(unit.triangles.data(),
                                unit.triangles.data() + unit.triangles.size());
    InstancedMesh mesh = makeInstanced(vertices, indices);
    const GLsizei vertex_stride = 6 * sizeof(float);
    attribute(0, 3, GL_FLOAT, GL_FALSE, vertex_stride, 0, 0);
    attribute(1, 3, GL_FLOAT, GL_FALSE, vertex_stride, 3 * sizeof(float), 0);
    gl->BindBuffer(GL_ARRAY_BUFFER, mesh.instance_buffer);
    const GLsizei stride = sizeof(GlyphInstance);
    for (GLuint row = 0; row < 3; ++row) {
      attribute(2 + row, 4, GL_FLOAT, GL_FALSE, stride,
                offsetof(GlyphInstance, model_rows) + 4 * row * sizeof(float), 1);
    }
    for (GLuint column = 0; column < 3; ++column) {
      attribute(5 + column, 3, GL_FLOAT, GL_FALSE, stride,
                offsetof(GlyphInstance, normal_columns) + 3 * column * sizeof(float), 1);
    }
    attribute(8, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, offsetof(GlyphInstance, color), 1);
    gl->BindVertexArray(0);
    return mesh;
  }

  InstancedMesh makeScreen(const std::vector<float>& corners, const std::vector<GLuint>& indices) {
    InstancedMesh mesh = makeInstanced(corners, indices);
    attribute(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), 0, 0);
    gl->BindBuffer(GL_ARRAY_BUFFER, mesh.instance_buffer);
    const GLsizei stride = sizeof(ScreenInstance);
    attribute(1, 3, GL_FLOAT, GL_FALSE, stride, offsetof(ScreenInstance, start), 1);
    attribute(2, 3, GL_FLOAT, GL_FALSE, stride, offsetof(ScreenInstance, end), 1);
    attribute(3, 1, GL_FLOAT, GL_FALSE, stride, offsetof(ScreenInstance, half_width_pixels), 1);
    attribute(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, offsetof(ScreenInstance, color), 1);
    gl->BindVertexArray(0);
    return mesh;
  }

  void makeScreenMeshes() {
    // Quad corners (t, u, v): square caps, half a width beyond each end, so that segments
    // meeting at a point join without a notch.
    screen_quad = makeScreen({0, -1, -1, 0, 1, -1, 1, 1, 1, 1, -1, 1}, {0, 1, 2, 0, 2, 3});
    // A 32-gon: its edges are real geometry, so multisampling smooths them like any other.
    constexpr int kSides = 32;
    constexpr double kPi = 3.14159265358979323846;
    std::vector<float> disc = {0, 0, 0};
    std::vector<GLuint> fan;
    for (int i = 0; i < kSides; ++i) {
      const double angle = 2.0 * kPi * i / kSides;
      disc.insert(disc.end(),
                  {0.0f, static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))});
      fan.insert(fan.end(),
                 {0u, static_cast<GLuint>(1 + i), static_cast<GLuint>(1 + (i + 1) % kSides)});
    }
    screen_disc = makeScreen(disc, fan);
  }

  void resizeTargets(int width, int height) {
    if (width == target_width && height == target_height) return;
    // Storage is respecified in place: the same GL names serve every size, so nothing leaks
    // however many sizes a process renders.
    const int samples = options.samples;
    gl->BindRenderbuffer(GL_RENDERBUFFER, draw_color);
    if (samples > 1) {
      gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      GLint actual = 0;
      gl->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
      if (actual != samples) {
        // Pinned: a driver silently rounding the count up would change every picture.
        throw std::runtime_error("renderer: asked for " + std::to_string(samples) +
                                 " samples, the driver gave " + std::to_string(actual));
      }
    } else {
      gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    }
    gl->BindRenderbuffer(GL_RENDERBUFFER, draw_depth);
    if (samples > 1) {
      gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width,
                                         height);
    } else {
      gl->RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    }
    gl->BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth);
    checkComplete("draw framebuffer");
    if (samples > 1) {
      gl->BindRenderbuffer(GL_RENDERBUFFER, resolve_color);
      gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
      gl->BindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer);
      gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  resolve_color);
      checkComplete("resolve framebuffer");
    }
    gl->BindRenderbuffer(GL_RENDERBUFFER, 0);
    checkGlError(*gl, "resizing render targets");
    target_width = width;
    target_height = height;
  }

  void checkComplete(const char* what) const {
    const GLenum status = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(std::string("renderer: ") + what + " is incomplete (status " +
                               std::to_string(status) + ")");
    }
  }

  template <typename T>
  void upload(GLuint buffer, const std::vector<T>& data) const {
    if (data.empty()) return;
    gl->BindBuffer(GL_ARRAY_BUFFER, buffer);
    // Respecifying the whole store orphans the previous frame's data instead of waiting on it.
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                   GL_STREAM_DRAW);
  }

  void setCommonUniforms(const ShaderProgram& program, const Eigen::Matrix4f& view,
                         const Eigen::Matrix4f& projection) const {
    gl->UseProgram(program.id());
    gl->UniformMatrix4fv(program.uniform("uView"), 1, GL_FALSE, view.data());
    gl->UniformMatrix4fv(program.uniform("uProjection"), 1, GL_FALSE, projection.data());
  }

  void drawMesh(const MeshDraw& draw) const {
    gl->Uniform1f(mesh_program.uniform("uOpacity"), draw.opacity);
    gl->Uniform1f(mesh_program.uniform("uWireframeWidth"), draw.wireframe_width);
    gl->Uniform3f(mesh_program.uniform("uWireframeColor"), draw.wireframe_color[0],
                  draw.wireframe_color[1], draw.wireframe_color[2]);
    gl->DrawArrays(GL_TRIANGLES, draw.first, draw.count);
  }

  void drawInstanced(const InstancedMesh& mesh, size_t instances) const {
    if (instances == 0) return;
    gl->BindVertexArray(mesh.vertex_array);
    gl->DrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr,
                              static_cast<GLsizei>(instances));
  }

  void checkImageSize(int width, int height) const {
    if (width < 1 || height < 1 || width > max_renderbuffer_size ||
        height > max_renderbuffer_size) {
      throw std::invalid_argument("renderer: image size " + std::to_string(width) + "x" +
                                  std::to_string(height) + " outside [1, " +
                                  std::to_string(max_renderbuffer_size) + "]");
    }
  }

  // The camera's matrices for one frame.
  struct FrameMatrices {
    Eigen::Matrix4d view_d;      // world -> eye
    Eigen::Matrix4f view;        // view_d, as the shaders take it
    Eigen::Matrix4f projection;  // eye -> clip, y flipped
  };

  static FrameMatrices frameMatrices(const Camera& camera, int width, int height) {
    FrameMatrices frame;
    frame.view_d = camera.viewMatrix(width, height);
    // Flipping y in clip space makes GL's bottom-up rows come out top-down, as images are
    // stored, so the read needs no flip; it also mirrors the winding, hence GL_CW below.
    Eigen::Matrix4d flip_y = Eigen::Matrix4d::Identity();
    flip_y(1, 1) = -1.0;
    const Eigen::Matrix4d projection_d = flip_y * camera.projectionMatrix(width, height);
    frame.view = toFloat(frame.view_d);
    frame.projection = toFloat(projection_d);
    return frame;
  }

  using SphereLevels = std::array<std::vector<GlyphInstance>, 3>;

  // The sphere instances by the unit sphere they are drawn with, coarser the smaller their
  // image.
  static SphereLevels spheresByDetail(const SceneGeometry& geometry, const Camera& camera,
                                      const Eigen::Matrix4d& view_d, int width, int height) {
    SphereLevels sphere_levels;
    const double pixels_per_unit_at_depth_one =
        0.5 * height * camera.projectionMatrix(width, height)(1, 1);
    for (const GlyphInstance& sphere : geometry.glyphs[kGlyphSphere]) {
      const Eigen::Vector3d center(sphere.model_rows[3], sphere.model_rows[7],
                                   sphere.model_rows[11]);
      const double depth = -(view_d * center.homogeneous()).z();
      const double radius_pixels =
          depth > 0.0 ? sphere.model_rows[0] * pixels_per_unit_at_depth_one / depth : 1e9;
      const int level = radius_pixels < kCoarseSpherePixels   ? 0
                        : radius_pixels < kMediumSpherePixels ? 1
                                                              : 2;
      sphere_levels[static_cast<size_t>(level)].push_back(sphere);
    }
    return sphere_levels;
  }

  void uploadGeometry(const SceneGeometry& geometry, const SphereLevels& sphere_levels) const {
    upload(mesh_vertex_buffer, geometry.mesh_vertices);
    for (size_t level = 0; level < 3; ++level)
      upload(spheres[level].instance_buffer, sphere_levels[level]);
    upload(cylinder.instance_buffer, geometry.glyphs[kGlyphCylinder]);
    upload(cone.instance_buffer, geometry.glyphs[kGlyphCone]);
    upload(box.instance_buffer, geometry.glyphs[kGlyphBox]);
    upload(screen_quad.instance_buffer, geometry.screen_segments);
    upload(screen_disc.instance_buffer, geometry.screen_points);
  }

  // Binds and clears the draw target and sets the state the opaque passes draw with.
  void beginFrame(int width, int height) const {
    gl->BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
    const GLenum color_attachment = GL_COLOR_ATTACHMENT0;
    gl->DrawBuffers(1, &color_attachment);
    gl->Viewport(0, 0, width, height);
    gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl->DepthMask(GL_TRUE);
    gl->ClearColor(options.background[0], options.background[1], options.background[2], 1.0f);
    gl->ClearDepth(1.0);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->Disable(GL_BLEND);
    gl->Disable(GL_CULL_FACE);
    gl->FrontFace(GL_CW);
    if (options.samples > 1) gl->Enable(GL_MULTISAMPLE);
  }

  // Draws the opaque meshes; returns the translucent ones, in scene order, for the last pass.
  std::vector<const MeshDraw*> drawOpaqueMeshes(const SceneGeometry& geometry,
                                                const FrameMatrices& frame) const {
    std::vector<const MeshDraw*> transparent;
    setCommonUniforms(mesh_program, frame.view, frame.projection);
    gl->BindVertexArray(mesh_vertex_array);
    for (const MeshDraw& draw : geometry.mesh_draws) {
      if (draw.opacity >= 1.0f) {
        drawMesh(draw);
      } else if (draw.opacity > 0.0f) {
        transparent.push_back(&draw);
      }
    }
    return transparent;
  }

  void drawGlyphs(const SceneGeometry& geometry, const SphereLevels& sphere_levels,
                  const FrameMatrices& frame) const {
    setCommonUniforms(glyph_program, frame.view, frame.projection);
    gl->Uniform1f(glyph_program.uniform("uOpacity"), 1.0f);
    gl->Uniform1f(glyph_program.uniform("uWireframeWidth"), 0.0f);
    gl->Uniform3f(glyph_program.uniform("uWireframeColor"), 0.0f, 0.0f, 0.0f);
    for (size_t level = 0; level < 3; ++level)
      drawInstanced(spheres[level], sphere_levels[level].size());
    drawInstanced(cylinder, geometry.glyphs[kGlyphCylinder].size());
    drawInstanced(cone, geometry.glyphs[kGlyphCone].size());
    drawInstanced(box, geometry.glyphs[kGlyphBox].size());
  }

  // Pixel-sized segments and points.
  void drawScreenInstances(const SceneGeometry& geometry, const FrameMatrices& frame, int width,
                           int height) const {
    setCommonUniforms(screen_program, frame.view, frame.projection);
    gl->Uniform2f(screen_program.uniform("uViewportPixels"), static_cast<float>(width),
                  static_cast<float>(height));
    gl->Uniform1f(screen_program.uniform("uDepthBias"), kScreenDepthBias);
    drawInstanced(screen_quad, geometry.screen_segments.size());
    drawInstanced(screen_disc, geometry.screen_points.size());
  }

  // Transparent meshes last, farthest first, without writing depth so that all of them show
  // through each other. Back faces before front faces gives convex shells the right order.
  void drawTransparentMeshes(std::vector<const MeshDraw*>& transparent,
                             const FrameMatrices& frame) const {
    if (transparent.empty()) return;
    const Eigen::Matrix4d& view_d = frame.view_d;
    std::stable_sort(
        transparent.begin(), transparent.end(), [&](const MeshDraw* a, const MeshDraw* b) {
          return (view_d * a->center.homogeneous()).z() < (view_d * b->center.homogeneous()).z();
        });
    setCommonUniforms(mesh_program, frame.view, frame.projection);
    gl->BindVertexArray(mesh_vertex_array);
    gl->Enable(GL_BLEND);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl->DepthMask(GL_FALSE);
    gl->Enable(GL_CULL_FACE);
    for (const MeshDraw* draw : transparent) {
      gl->CullFace(GL_FRONT);
      drawMesh(*draw);
      gl->CullFace(GL_BACK);
      drawMesh(*draw);
    }
    gl->Disable(GL_CULL_FACE);
    gl->DepthMask(GL_TRUE);
    gl->Disable(GL_BLEND);
  }

  // Resolves the multisampled target into the single-sample one; returns the framebuffer to
  // read the picture from.
  GLuint resolve(int width, int height) const {
    if (options.samples <= 1) return draw_framebuffer;
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, draw_framebuffer);
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_framebuffer);
    gl->BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    return resolve_framebuffer;
  }

  // The picture in `read_framebuffer`, as BGR.
  cv::Mat readBack(GLuint read_framebuffer, int width, int height) {
    // RGBA matches the renderbuffer, so llvmpipe copies rows as they are (0.08 ms at 1024^2,
    // against 0.7 ms for a GL_BGR read that swizzles pixel by pixel); OpenCV then drops alpha
    // and swaps channels in 0.1 ms.
    readback.create(height, width, CV_8UC4);
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, read_framebuffer);
    gl->ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data);
    cv::Mat image;
    cv::cvtColor(readback, image, cv::COLOR_RGBA2BGR);
    return image;
  }

  cv::Mat render(const Scene& scene, const Camera& camera, int width, int height) {
    checkImageSize(width, height);
    const auto prepare_start = Clock::now();
    // Flattening validates the scene, so bad input throws before any GL state changes.
    SceneGeometry geometry = buildSceneGeometry(scene);
    context->makeCurrent();
    resizeTargets(width, height);
    const FrameMatrices frame = frameMatrices(camera, width, height);
    const SphereLevels sphere_levels =
        spheresByDetail(geometry, camera, frame.view_d, width, height);
    uploadGeometry(geometry, sphere_levels);
    timings.prepare_ms = millisecondsSince(prepare_start);

    const auto draw_start = Clock::now();
    beginFrame(width, height);
    std::vector<const MeshDraw*> transparent = drawOpaqueMeshes(geometry, frame);
    drawGlyphs(geometry, sphere_levels, frame);
    drawScreenInstances(geometry, frame, width, height);
    drawTransparentMeshes(transparent, frame);
    gl->BindVertexArray(0);
    const GLuint read_framebuffer = resolve(width, height);
    gl->Finish();
    timings.draw_ms = millisecondsSince(draw_start);

    const auto read_start = Clock::now();
    cv::Mat image = readBack(read_framebuffer, width, height);
    timings.readback_ms = millisecondsSince(read_start);
    // The resolve left the single-sample target bound for drawing; rebind the multisampled one
    // for both reading and drawing so nothing issued later lands, un-anti-aliased, in the
    // resolve target.
    gl->BindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer);
    checkGlError(*gl, "render");
    return image;
  }
};

Renderer::Renderer(GlContext& context, const RendererOptions& options)
    : impl_(std::make_unique<Impl>(context, options)) {}
Renderer::Renderer(Renderer&& other) noexcept = default;
Renderer& Renderer::operator=(Renderer&& other) noexcept = default;
Renderer::~Renderer() = default;

cv::Mat Renderer::render(const Scene& scene, const Camera& camera, int width, int height) {
  return impl_->render(scene, camera, width, height);
}

void Renderer::setBackground(const Rgb& rgb) { impl_->options.background = rgb; }
const RendererOptions& Renderer::options() const { return impl_->options; }
const RenderTimings& Renderer::lastTimings() const { return impl_->timings; }

}  // namespace dk::render
