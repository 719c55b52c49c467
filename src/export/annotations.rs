//! `--annotations`: the pixel position of every named point of a figure (from the same
//! projection the vector figures are drawn with), for placing LaTeX labels over a figure,
//! the box of every text it sets (labels, captions, legend lines), and the figure's
//! description, for its alt text.

use crate::projected::named_points;
use crate::projected::obstacles::Frame2d;
use crate::projected::placement::{Role, place_texts};
use crate::scene::{Camera, Scene};
use serde::Serialize;
use std::collections::BTreeMap;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AnnotatedPoint {
    pub world: [f64; 3],
    /// (x right, y down) from the top-left corner of the image.
    pub pixel: [f64; 2],
    /// False when the unit sphere hides the point.
    pub visible: bool,
}

/// A text of the figure and the box around its glyphs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AnnotatedText {
    pub text: String,
    /// "label", "caption" or "legend".
    pub kind: &'static str,
    /// [x0, y0, x1, y1] in pixels, (x right, y down) from the top-left corner of the image.
    #[serde(rename = "box")]
    pub bounds: [f64; 4],
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Annotations {
    pub width: u32,
    pub height: u32,
    /// Row-major; maps world points (column vectors, w = 1) to clip space.
    pub clip_from_world: [[f64; 4]; 4],
    pub points: BTreeMap<String, AnnotatedPoint>,
    /// Every text where the figure sets it (`placement`, shared by all formats).
    pub labels: Vec<AnnotatedText>,
    /// The figure in words (`scene::describe`), for alt text; absent when not given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

impl Annotations {
    /// The annotations of `scene` in an image of `width × height` pixels, `pixels_per_point`
    /// of them to a point (`--scale`).
    pub fn new(
        scene: &Scene,
        camera: &Camera,
        width: u32,
        height: u32,
        pixels_per_point: f64,
    ) -> Annotations {
        let m = scene.clip_from_world;
        let rows = m.transpose().to_cols_array_2d();
        let points = named_points(scene, camera, width, height)
            .into_iter()
            .map(|p| {
                (
                    p.name.to_string(),
                    AnnotatedPoint {
                        world: p.world.to_array(),
                        pixel: p.pixel,
                        visible: p.visible,
                    },
                )
            })
            .collect();
        let frame = Frame2d {
            origin: [0.0, 0.0],
            size: [f64::from(width), f64::from(height)],
            units_per_point: pixels_per_point,
        };
        let labels = place_texts(scene, frame)
            .into_iter()
            .map(|placed| AnnotatedText {
                kind: match placed.role {
                    Role::Caption => "caption",
                    Role::Legend => "legend",
                    Role::Label => "label",
                },
                bounds: [
                    placed.rect.min[0],
                    placed.rect.min[1],
                    placed.rect.max[0],
                    placed.rect.max[1],
                ],
                text: placed.text,
            })
            .collect();
        Annotations {
            width,
            height,
            clip_from_world: rows,
            points,
            labels,
            description: None,
        }
    }

    /// These annotations with the figure's description.
    pub fn with_description(self, description: String) -> Annotations {
        Annotations {
            description: Some(description),
            ..self
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain numbers serialise")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Params, build_scene};

    #[test]
    fn origin_is_the_centre_and_rows_are_rows() {
        let params = Params::default();
        let scene = build_scene(&params, 800.0 / 600.0);
        let a = Annotations::new(&scene, &params.camera, 800, 600, 1.0);
        let origin = &a.points["origin"];
        assert!((origin.pixel[0] - 400.0).abs() < 1e-9 && origin.pixel[1] > 300.0);
        assert!(origin.visible);
        assert_eq!(a.points.len(), 11);
        let theta = a
            .labels
            .iter()
            .find(|l| l.text == "θ = 45°")
            .expect("θ's label");
        let [x0, y0, x1, y1] = theta.bounds;
        assert!(0.0 <= x0 && x0 < x1 && x1 <= 800.0 && 0.0 <= y0 && y0 < y1 && y1 <= 600.0);
        assert_eq!(theta.kind, "label");
        // Row-major: row 3 (w) dotted with (Q, 1) is Q's clip w.
        let q = &a.points["Q"];
        let clip = scene.clip_from_world * glam::DVec3::from_array(q.world).extend(1.0);
        let row = a.clip_from_world[3];
        let w = row[0] * q.world[0] + row[1] * q.world[1] + row[2] * q.world[2] + row[3];
        assert!((w - clip.w).abs() < 1e-12);
    }
}
