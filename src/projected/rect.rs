//! An axis-aligned box in image coordinates: what labels, obstacles and the picture's edges
//! are measured with. A leaf of the projection.

/// An axis-aligned box in image coordinates (x right, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub min: [f64; 2],
    pub max: [f64; 2],
}

impl Rect {
    pub fn from_center_size(center: [f64; 2], size: [f64; 2]) -> Rect {
        Rect {
            min: [center[0] - size[0] / 2.0, center[1] - size[1] / 2.0],
            max: [center[0] + size[0] / 2.0, center[1] + size[1] / 2.0],
        }
    }

    pub fn from_min_size(min: [f64; 2], size: [f64; 2]) -> Rect {
        Rect {
            min,
            max: [min[0] + size[0], min[1] + size[1]],
        }
    }

    pub fn center(&self) -> [f64; 2] {
        [
            (self.min[0] + self.max[0]) / 2.0,
            (self.min[1] + self.max[1]) / 2.0,
        ]
    }

    pub fn expand(&self, by: f64) -> Rect {
        Rect {
            min: [self.min[0] - by, self.min[1] - by],
            max: [self.max[0] + by, self.max[1] + by],
        }
    }

    /// The smallest box around `points`; none for no points.
    pub fn around(points: impl IntoIterator<Item = [f64; 2]>) -> Option<Rect> {
        points.into_iter().fold(None, |rect, [x, y]| {
            Some(match rect {
                None => Rect {
                    min: [x, y],
                    max: [x, y],
                },
                Some(Rect { min, max }) => Rect {
                    min: [min[0].min(x), min[1].min(y)],
                    max: [max[0].max(x), max[1].max(y)],
                },
            })
        })
    }

    /// Whether `other` lies wholly inside.
    pub fn contains(&self, other: &Rect) -> bool {
        self.min[0] <= other.min[0]
            && self.min[1] <= other.min[1]
            && other.max[0] <= self.max[0]
            && other.max[1] <= self.max[1]
    }

    pub fn intersects(&self, other: &Rect) -> bool {
        self.min[0] <= other.max[0]
            && other.min[0] <= self.max[0]
            && self.min[1] <= other.max[1]
            && other.min[1] <= self.max[1]
    }
}
