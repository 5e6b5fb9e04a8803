// Perspective (pinhole) and orthographic cameras: world-space description and the render-space
// ray generator.
#pragma once

#include "lancer/core/math.h"
#include "lancer/core/ray.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <vector>

namespace lancer {

enum class Projection : uint8_t { Perspective, Orthographic };

/// A camera pose at one time (seconds).
struct CameraKey {
  double time = 0.0;
  DVec3 position{0.0};
  DVec3 look_at{0.0, 0.0, -1.0};
  DVec3 up{0.0, 1.0, 0.0};
};

/// The camera as loaded, in world space.
struct Camera {
  Projection projection = Projection::Perspective;
  DVec3 position{0.0, 0.0, 5.0};
  DVec3 look_at{0.0};
  DVec3 up{0.0, 1.0, 0.0};
  float fov_y_degrees = 40.0f;   // perspective: full vertical field of view
  float half_height = 1.0f;      // orthographic: half the view's height in scene units (glTF ymag)
  float near_clip = 0.0f;        // distance along the view axis where rays start
  float aperture_radius = 0.0f;  // thin lens: 0 = pinhole
  float focus_distance = 0.0f;   // along the view axis; 0 = the distance to look_at
  int blades = 0;                // polygonal aperture with this many blades; 0 = round
  std::vector<CameraKey> motion;  // poses over the shutter (sorted by time); empty = static
  /// A framing camera (the glTF loader's, for files without one): Scene::commit() moves it along
  /// +z so that the scene's bounds fill the image, whatever its size turns out to be.
  bool frame_scene = false;
};

/// Places cam (perspective, looking along -z at the box's centre, fov_y_degrees kept) on the +z
/// side of the box [lo, hi] at the distance where all eight corners are inside the image of
/// aspect width / height, with a 5 % margin on the tighter side.
void frame_box(Camera& cam, const DVec3& lo, const DVec3& hi, double aspect);

/// Generates primary rays in render space, where the camera sits at the origin.
class CameraRays {
 public:
  CameraRays() = default;
  /// The image aspect is width / height.
  CameraRays(const Camera& camera, int width, int height);
  /// With motion: the poses at normalised shutter times, relative to the render-space origin.
  CameraRays(const Camera& camera, int width, int height, double shutter_open, double shutter_close, const DVec3& origin);

  /// Ray through film position (x, y) in pixels, (0, 0) = top-left corner of the image;
  /// `lens` in [0,1)^2 picks the point on the aperture (ignored by a pinhole).
  Ray generate(float x, float y, const Vec2& lens = Vec2(0.5f), float time = 0.0f) const;

  /// Whether rays need lens samples (a thin lens with an aperture).
  bool has_aperture() const { return m_aperture > 0.0f; }

  /// For a camera far from a small scene: render space is centred on the scene instead, the
  /// camera sits at `eye` (render space, double), and camera rays are built in double precision
  /// and start `advance` along the ray, near the scene, so that float rays keep their precision.
  void set_far(const DVec3& eye, double advance);

  Vec3 forward() const { return m_forward; }

  /// Camera-space depth of render-space point p at shutter time `time`: its distance from the
  /// eye along the view axis (OpenEXR's Z).
  double view_depth(const Vec3& p, float time = 0.0f) const;

 private:
  Projection m_projection = Projection::Perspective;
  Vec3 m_forward{0.0f, 0.0f, -1.0f};
  Vec3 m_right{1.0f, 0.0f, 0.0f};
  Vec3 m_up{0.0f, 1.0f, 0.0f};
  /// The pose at normalised shutter time `time` (the static one without motion).
  void pose_at(float time, Vec3& eye, Vec3& right, Vec3& up, Vec3& forward) const;

  float m_half_y = 0.36f;  // tan(fov/2) for perspective, half height for orthographic
  float m_half_x = 0.36f;
  float m_inv_width = 1.0f;
  float m_inv_height = 1.0f;
  float m_near = 0.0f;
  float m_aperture = 0.0f;
  float m_focus = 1.0f;
  int m_blades = 0;
  // motion: normalised key times, positions (render space) and orientations
  std::vector<float> m_key_times;
  std::vector<Vec3> m_key_positions;
  std::vector<glm::quat> m_key_orientations;  // columns right, up, -forward
  // far camera (double precision)
  bool m_far = false;
  DVec3 m_eye{0.0}, m_dforward{0.0}, m_dright{0.0}, m_dup{0.0};
  double m_advance = 0.0;
};

/// A point in the unit disk (concentric mapping), or in the regular n-gon inscribed in it.
Vec2 sample_aperture(const Vec2& u, int blades);

}  // namespace lancer
