//! The orbit camera: it looks at the origin from azimuth AZ and elevation EL (degrees), +z
//! up, with a perspective or an orthographic projection, and never flips at the poles.

use glam::{DMat4, DVec3, DVec4};

/// How the view is projected.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum Projection {
    /// Perspective with this vertical field of view (degrees).
    Perspective { fov_deg: f64 },
    /// Orthographic, framing what a perspective camera with this field of view frames at the
    /// origin.
    Orthographic { fov_deg: f64 },
}

/// The default view: x out of the page to the lower left, y to the right, z up.
pub const TEXTBOOK_AZIMUTH_DEG: f64 = 25.0;
pub const TEXTBOOK_ELEVATION_DEG: f64 = 20.0;
pub const DEFAULT_DISTANCE: f64 = 7.0;
pub const DEFAULT_FOV_DEG: f64 = 27.0;
/// The point the camera looks at: a little above the origin, since the figure reaches higher
/// (z, k and their labels) than it reaches down.
pub const TARGET: DVec3 = DVec3::new(0.0, 0.0, 0.18);
/// Viewports narrower than this (width / height) widen the field of view to keep the
/// figure's whole width: a 4:3 picture frames the figure as the field of view says.
pub const NARROWEST_FRAMED_ASPECT: f64 = 4.0 / 3.0;

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Camera {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    pub distance: f64,
    pub projection: Projection,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            azimuth_deg: TEXTBOOK_AZIMUTH_DEG,
            elevation_deg: TEXTBOOK_ELEVATION_DEG,
            distance: DEFAULT_DISTANCE,
            projection: Projection::Perspective {
                fov_deg: DEFAULT_FOV_DEG,
            },
        }
    }
}

impl Camera {
    /// The unit vector from the origin towards the eye:
    /// `(cos EL cos AZ, cos EL sin AZ, sin EL)`.
    pub fn eye_direction(&self) -> DVec3 {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin())
    }

    pub fn eye(&self) -> DVec3 {
        TARGET + self.eye_direction() * self.distance
    }

    /// The unit vector from `point` along the line of sight towards the eye: towards the
    /// eye itself in perspective, along the eye direction in the orthographic view.
    pub fn toward_eye_from(&self, point: DVec3) -> DVec3 {
        match self.projection {
            Projection::Perspective { .. } => (self.eye() - point)
                .try_normalize()
                .unwrap_or_else(|| self.eye_direction()),
            Projection::Orthographic { .. } => self.eye_direction(),
        }
    }

    /// The screen's up direction: the derivative of the eye direction along the elevation,
    /// so it is z projected on the view plane everywhere but at the poles, where it is still
    /// well defined (and continuous in the azimuth).
    pub fn up(&self) -> DVec3 {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        DVec3::new(-el.sin() * az.cos(), -el.sin() * az.sin(), el.cos())
    }

    pub fn view_from_world(&self) -> DMat4 {
        DMat4::look_at_rh(self.eye(), TARGET, self.up())
    }

    /// Clip space as wgpu takes it (depth in [0, 1]) for a viewport of this aspect ratio.
    /// The tangent of half the vertical field of view for this aspect ratio: the field of
    /// view as set where the viewport is at least 4:3, and wider where it is narrower, so
    /// that the figure's width (the y axis and its label) is never cut off.
    fn half_height_tangent(fov_deg: f64, aspect: f64) -> f64 {
        let tangent = (fov_deg.to_radians() / 2.0).tan();
        tangent * (NARROWEST_FRAMED_ASPECT / aspect).max(1.0)
    }

    pub fn clip_from_view(&self, aspect: f64) -> DMat4 {
        let (near, far) = (0.05, self.distance + 10.0);
        match self.projection {
            Projection::Perspective { fov_deg } => {
                let fov = 2.0 * Camera::half_height_tangent(fov_deg, aspect).atan();
                DMat4::perspective_rh(fov, aspect, near, far)
            }
            Projection::Orthographic { fov_deg } => {
                let half_height = self.distance * Camera::half_height_tangent(fov_deg, aspect);
                let half_width = half_height * aspect;
                DMat4::orthographic_rh(
                    -half_width,
                    half_width,
                    -half_height,
                    half_height,
                    near,
                    far,
                )
            }
        }
    }

    /// The radius of the unit sphere's outline on screen, as a fraction of half the
    /// viewport's height (for a sphere seen straight on: the figure's is a few per cent off
    /// the axis, which changes it by less than a thousandth).
    pub fn sphere_radius_on_screen(&self, aspect: f64) -> f64 {
        self.ball_radius_on_screen(1.0, aspect)
    }

    /// The same for a ball of `radius` about the origin.
    pub fn ball_radius_on_screen(&self, radius: f64, aspect: f64) -> f64 {
        match self.projection {
            Projection::Perspective { fov_deg } => {
                let distance = self.eye().length().max(radius + 1e-9);
                let half_angle = (radius / distance).asin();
                half_angle.tan() / Camera::half_height_tangent(fov_deg, aspect)
            }
            Projection::Orthographic { fov_deg } => {
                radius / (self.distance * Camera::half_height_tangent(fov_deg, aspect))
            }
        }
    }

    pub fn clip_from_world(&self, aspect: f64) -> DMat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// Where `world` lands on screen, x right and y up, in units of the view's depth (the
    /// perspective divide, none in the orthographic view): the picture up to one scale
    /// that depends on the field of view and the viewport only, so directions and angles
    /// on screen are those of every viewport. `None` at or behind the eye.
    pub fn on_screen(&self, world: DVec3) -> Option<glam::DVec2> {
        let view = self.view_from_world().transform_point3(world);
        match self.projection {
            Projection::Perspective { .. } => {
                (view.z < 0.0).then(|| glam::DVec2::new(view.x, view.y) / -view.z)
            }
            Projection::Orthographic { .. } => Some(glam::DVec2::new(view.x, view.y)),
        }
    }

    /// The camera looking from azimuth `azimuth_deg` and elevation `elevation_deg`, all else
    /// as this one.
    pub fn looking_from(self, azimuth_deg: f64, elevation_deg: f64) -> Camera {
        Camera {
            azimuth_deg,
            elevation_deg,
            ..self
        }
    }

    /// Whether the unit sphere hides `point` from the eye (the point itself on or outside
    /// the sphere). Points on the near hemisphere, and the sphere's silhouette, are visible.
    pub fn sphere_hides(&self, point: DVec3) -> bool {
        if point.length() < 1.0 - 1e-9 {
            // Inside the translucent sphere: seen through it, not hidden behind it.
            return false;
        }
        let origin = match self.projection {
            Projection::Perspective { .. } => self.eye(),
            Projection::Orthographic { .. } => point + self.eye_direction() * (self.distance + 2.0),
        };
        sphere_between(origin, point)
    }
}

/// Whether the unit sphere lies between `origin` (outside it) and `point`:
/// |origin + t (point − origin)|² = 1 for some t in (0, 1 − ε).
pub fn sphere_between(origin: DVec3, point: DVec3) -> bool {
    let d = point - origin;
    let (a, b, c) = (
        d.length_squared(),
        2.0 * origin.dot(d),
        origin.length_squared() - 1.0,
    );
    let discriminant = b * b - 4.0 * a * c;
    if discriminant <= 0.0 {
        return false;
    }
    let t_near = (-b - discriminant.sqrt()) / (2.0 * a);
    t_near > 0.0 && t_near < 1.0 - 1e-6
}

/// Where a world point lands in an image of `width × height` pixels: x right, y down, from
/// the top-left corner. `None` when the point is behind the eye.
pub fn pixel_of(
    clip_from_world: &DMat4,
    world: DVec3,
    width: f64,
    height: f64,
) -> Option<[f64; 2]> {
    let clip: DVec4 = *clip_from_world * world.extend(1.0);
    if clip.w <= 0.0 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    Some([(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest distance (pixels) from the projected centre to the projected outline of
    /// the unit sphere: the circle where the lines of sight graze it.
    fn outline_radius_pixels(camera: &Camera, aspect: f64, height: f64) -> f64 {
        let m = camera.clip_from_world(aspect);
        let width = height * aspect;
        let centre = pixel_of(&m, DVec3::ZERO, width, height).unwrap();
        let toward_eye = camera.eye_direction();
        let side = toward_eye.any_orthonormal_vector();
        let other = toward_eye.cross(side);
        let (lift, radius) = match camera.projection {
            Projection::Perspective { .. } => {
                let d = camera.eye().length();
                (1.0 / d, (1.0 - 1.0 / (d * d)).sqrt())
            }
            Projection::Orthographic { .. } => (0.0, 1.0),
        };
        (0..720)
            .map(|i| {
                let a = f64::from(i).to_radians() / 2.0;
                let p =
                    camera.eye().normalize() * lift + (side * a.cos() + other * a.sin()) * radius;
                let q = pixel_of(&m, p, width, height).unwrap();
                (q[0] - centre[0]).hypot(q[1] - centre[1])
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_sphere_s_radius_on_screen_is_its_outline_s() {
        for projection in [
            Projection::Perspective { fov_deg: 27.0 },
            Projection::Orthographic { fov_deg: 27.0 },
        ] {
            for (distance, aspect) in [
                (7.0, 4.0 / 3.0),
                (3.0, 1.0),
                (7.0, 16.0 / 9.0),
                (12.0, 0.75),
            ] {
                let camera = Camera {
                    distance,
                    projection,
                    ..Camera::default()
                };
                let found = outline_radius_pixels(&camera, aspect, 600.0);
                let said = camera.sphere_radius_on_screen(aspect) * 300.0;
                assert!(
                    (found - said).abs() < 0.01 * found,
                    "{projection:?} at {distance}, {aspect}: {said} against {found}"
                );
            }
        }
    }

    #[test]
    fn textbook_view_puts_x_lower_left_y_right_z_up() {
        let camera = Camera::default();
        let m = camera.clip_from_world(4.0 / 3.0);
        let (w, h) = (800.0, 600.0);
        let o = pixel_of(&m, DVec3::ZERO, w, h).unwrap();
        let t = pixel_of(&m, TARGET, w, h).unwrap();
        assert!((t[0] - 400.0).abs() < 1e-9 && (t[1] - 300.0).abs() < 1e-9);
        assert!((o[0] - 400.0).abs() < 1e-9 && o[1] > 300.0);
        let x = pixel_of(&m, DVec3::X, w, h).unwrap();
        let y = pixel_of(&m, DVec3::Y, w, h).unwrap();
        let z = pixel_of(&m, DVec3::Z, w, h).unwrap();
        assert!(x[0] < o[0] && x[1] > o[1], "x lower left: {x:?}");
        assert!(y[0] > o[0] + 100.0, "y to the right: {y:?}");
        assert!(
            z[1] < o[1] - 100.0 && (z[0] - o[0]).abs() < 1e-6,
            "z up: {z:?}"
        );
    }

    #[test]
    fn never_flips_at_the_poles() {
        for el in [89.9, 90.0, 90.1, -90.0] {
            let camera = Camera {
                elevation_deg: el,
                ..Camera::default()
            };
            assert!(camera.up().dot(camera.eye_direction()).abs() < 1e-12);
            assert!(camera.view_from_world().is_finite());
        }
        let below = Camera {
            elevation_deg: 89.9,
            ..Camera::default()
        }
        .up();
        let above = Camera {
            elevation_deg: 90.1,
            ..Camera::default()
        }
        .up();
        assert!((below - above).length() < 0.01);
    }

    #[test]
    fn the_sphere_hides_the_far_side() {
        let camera = Camera::default();
        let toward = (camera.eye() - TARGET).normalize();
        assert!(!camera.sphere_hides(toward));
        assert!(camera.sphere_hides(-toward));
        assert!(!camera.sphere_hides(toward * 3.0));
        assert!(!camera.sphere_hides(DVec3::ZERO));
        let ortho = Camera {
            projection: Projection::Orthographic { fov_deg: 30.0 },
            ..camera
        };
        assert!(ortho.sphere_hides(-toward) && !ortho.sphere_hides(toward));
    }
}
