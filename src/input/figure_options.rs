//! The options of one figure, as `eulerlab render` flags or as a table of a scene file (the
//! same names), and their validation into what the renderer takes. Pure; no GPU.

use super::print_width::PrintWidth;
use super::rotation::{AngleUnit, RotationArgs, parse_numbers};
use super::{InputError, Origin, shown_number};
use crate::figure_format::{
    AnimationSpec, DEFAULT_FPS, DEFAULT_FRAMES, DEFAULT_HOLD_SECONDS, MAX_FRAMES, MAX_HOLD_SECONDS,
    OutputFormat, parse_animation_kind,
};
use crate::scene::{Background, Camera, Construction, ElementSet, Params, Projection, camera};
use serde::{Deserialize, Deserializer, Serialize};

/// Figure options; every one may be left out (the defaults give the lecture's example in
/// the textbook view at 800×600).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, clap::Args, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub struct FigureOptions {
    #[command(flatten)]
    #[serde(flatten)]
    pub rotation: RotationArgs,
    /// Angles of the rotation are in radians (default: degrees)
    #[arg(long, num_args = 0..=1, default_missing_value = "true", value_name = "BOOL")]
    pub radians: Option<bool>,
    /// Image size in pixels, before --scale [default: 800x600]
    #[arg(long, value_name = "WxH")]
    pub size: Option<String>,
    /// Multiplies the size, line widths and text (2 for print)
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub scale: Option<f64>,
    /// Camera azimuth and elevation in degrees; the eye is along (cos EL cos AZ, cos EL sin AZ, sin EL) [default: 25,20]
    #[arg(long, value_name = "AZ,EL", allow_hyphen_values = true)]
    pub view: Option<String>,
    /// Distance of the eye from the origin [default: 7]
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub distance: Option<f64>,
    /// Vertical field of view in degrees; with --ortho, the height framed is what this field of view frames at the origin [default: 27]
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub fov: Option<f64>,
    /// Orthographic projection instead of perspective (--fov and --distance still set how much it frames)
    #[arg(long, num_args = 0..=1, default_missing_value = "true", value_name = "BOOL")]
    pub ortho: Option<bool>,
    /// Show only these elements (comma-separated): sphere, grid, axes, frame, pole, q, path, spin, euler-axis, frame-c, gimbal, body, interpolation, legend, labels [default: all but frame-c, gimbal, body, interpolation and legend]
    #[arg(long, value_name = "LIST")]
    #[serde(default, deserialize_with = "list_or_string")]
    pub show: Option<String>,
    /// Hide these elements (comma-separated)
    #[arg(long, value_name = "LIST")]
    #[serde(default, deserialize_with = "list_or_string")]
    pub hide: Option<String>,
    /// Samples per pixel, 1 or 4 [default: 1 on a software rasteriser (llvmpipe, lavapipe,
    /// WARP), 4 on a GPU; every edge is anti-aliased either way]
    #[arg(long, value_name = "N")]
    pub msaa: Option<u32>,
    /// The decomposition the path shows: zyz (the north pole to Q) or zyx (the tip of x to n) [default: zyx when --zyx gives the rotation, else zyz]
    #[arg(long, value_name = "SEQ")]
    pub construction: Option<String>,
    /// white, transparent or dark [default: white]
    #[arg(long, value_name = "BG")]
    pub background: Option<String>,
    /// The file format: png, svg, pdf, tikz or gif [default: from the output's extension: .png, .svg, .pdf, .tex, .gif]
    #[arg(long, value_name = "FORMAT")]
    pub format: Option<String>,
    /// The printed width of an SVG, PDF or TikZ figure, e.g. 8cm, 80mm, 3.5in, 240pt (the height follows the aspect) [default: TikZ the document's \eulerlabwidth or \linewidth; SVG and PDF the size at 96 px/in]
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub width: Option<String>,
    /// With TikZ: write a whole `standalone` LaTeX document, not just the tikzpicture
    #[arg(long, num_args = 0..=1, default_missing_value = "true", value_name = "BOOL")]
    pub tikz_standalone: Option<bool>,
    /// Write an animation (APNG for .png, or GIF): construction, intrinsic, extrinsic, readings (both at once), euler-turn, gimbal-lock, interpolation or compose (with --compose A --then B: A then B, then B then A, from the identity)
    #[arg(long, value_name = "KIND")]
    pub animate: Option<String>,
    /// Frames of the animation, 1 to 1000; the last is the still figure [default: 60]
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub frames: Option<i64>,
    /// Frames per second of the animation, 1 to 60 [default: 20]
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub fps: Option<i64>,
    /// Seconds the animation's last frame (the still figure, where its point is) stays before it starts over, 0 to 60 [default: 2]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub hold: Option<f64>,
    /// How many times the animation plays, 1 to 1000, or 0 for ever [default: 0]
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub loops: Option<i64>,
    /// Where the interpolation element's paths start, one rotation as SEQ:A,B,C (ZYZ:30,45,60), matrix:…, axis-angle:… or quaternion:…; shows the interpolation [default: the identity]
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub from: Option<String>,
    /// Where they end, written as --from; shows the interpolation, and is the figure's rotation when no other is given [default: the figure's rotation]
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub to: Option<String>,
    /// Order matters: a first rotation A, written as --from; with --then B the figure draws B·A ("A then B" about the fixed axes x, y, z) as n, o, a and A·B ("B then A" about the fixed axes, which is "A then B" about the moving axes) as n′, o′, a′, both products' axis and angle in the captions
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub compose: Option<String>,
    /// The second rotation B of --compose, written as --from
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub then: Option<String>,
    /// A solid carried by the rotated frame: aircraft (nose n, left wing o, fin a: x forward, y left, z up) or gripper (fingers along a, sliding along o); shows the body element
    #[arg(long, value_name = "MODEL")]
    pub body: Option<String>,
    /// Keys of a scene-file table that are none of the above (an error there).
    #[arg(skip)]
    #[serde(flatten, skip_serializing)]
    pub unknown: std::collections::BTreeMap<String, toml::Value>,
}

impl FigureOptions {
    /// The first flag given that only `render` has a use for (a file's format, its printed
    /// width, its pixels' scale and samples, an animation written to a file): the window and
    /// the page refuse it rather than drop it.
    pub fn render_only_given(&self) -> Option<&'static str> {
        [
            ("format", self.format.is_some()),
            ("width", self.width.is_some()),
            ("scale", self.scale.is_some()),
            ("msaa", self.msaa.is_some()),
            ("tikz-standalone", self.tikz_standalone.is_some()),
            ("animate", self.animate.is_some()),
            ("frames", self.frames.is_some()),
            ("fps", self.fps.is_some()),
            ("hold", self.hold.is_some()),
            ("loops", self.loops.is_some()),
        ]
        .into_iter()
        .find_map(|(key, given)| given.then_some(key))
    }
}

/// A list of names as a TOML array or as one comma-separated string, kept as the string.
fn list_or_string<'de, D: Deserializer<'de>>(d: D) -> Result<Option<String>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum List {
        One(String),
        Many(Vec<String>),
    }
    Ok(Option::<List>::deserialize(d)?.map(|list| match list {
        List::One(s) => s,
        List::Many(v) => v.join(","),
    }))
}

/// A figure ready to render.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureSpec {
    pub params: Params,
    /// Pixels, scale included.
    pub width: u32,
    pub height: u32,
    pub scale: f32,
    /// Samples per pixel of the 3D pass, as given (`sample_count` fills in the default).
    pub msaa: Option<u32>,
    /// The format asked for with `--format` (else the output's extension decides).
    pub format: Option<OutputFormat>,
    /// TikZ as a whole `standalone` document.
    pub tikz_standalone: bool,
    /// The printed width of a vector figure (`--width`).
    pub print_width: Option<PrintWidth>,
    pub animation: Option<AnimationSpec>,
    pub warnings: Vec<String>,
}

impl FigureSpec {
    /// The format this figure is written in to `path`: `--format`, else the extension; an
    /// animation must be raster, and `--tikz-standalone` goes with TikZ only. `origin` names
    /// the options in errors.
    pub fn format_for(
        &self,
        path: &std::path::Path,
        origin: Origin,
    ) -> Result<OutputFormat, InputError> {
        let format = match self.format {
            Some(format) => format,
            None => OutputFormat::from_path(path).map_err(|e| InputError::invalid("-o", e))?,
        };
        if self.animation.is_some() && format.is_vector() {
            return Err(InputError::invalid(
                origin.name("animate"),
                format!(
                    "an animation is written as PNG (APNG) or GIF, not {}",
                    format.name()
                ),
            ));
        }
        if self.print_width.is_some() && !format.is_vector() {
            return Err(InputError::invalid(
                origin.name("width"),
                format!(
                    "a {} has pixels, not a printed width: give {} or {}",
                    format.name().to_uppercase(),
                    origin.name("size"),
                    origin.name("scale")
                ),
            ));
        }
        if self.tikz_standalone && format != OutputFormat::Tikz {
            return Err(InputError::invalid(
                origin.name("tikz-standalone"),
                format!("only TikZ output (.tex) has it, not {}", format.name()),
            ));
        }
        Ok(format)
    }
}

pub const DEFAULT_SIZE: (u32, u32) = (800, 600);

/// "WxH" with both sides at least 1; `label` names the input in errors.
pub fn parse_size(label: &str, text: &str) -> Result<(u32, u32), InputError> {
    let bad = || {
        InputError::invalid(
            label,
            format!(
                "'{}' is not WIDTHxHEIGHT, e.g. 800x600",
                super::shown_text(text)
            ),
        )
    };
    let (w, h) = text.trim().split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if w == 0 || h == 0 {
        return Err(InputError::invalid(
            label,
            format!("'{}' has a zero side", super::shown_text(text)),
        ));
    }
    Ok((w, h))
}

/// The camera of a figure whose view was not given: the textbook view, but where the
/// gimbal is drawn (shown, or brought in by the gimbal-lock animation) the view nearest it
/// from which every ring is seen open (`view_choice::gimbal_view`): from the textbook
/// view the middle ring of the lecture's example is edge-on. The intrinsic reading turns
/// about the rings' axes (z, the new y, the newest z), so it takes the same view: from the
/// textbook view its second turn is seen edge-on, and a slides down z's line over N. A
/// figure that shows the body takes the view nearest the textbook's where it reads (its
/// nose or approach across the line of sight: `view_choice::body_view`).
pub fn default_camera(params: &Params, animation: Option<crate::scene::AnimationKind>) -> Camera {
    use crate::scene::AnimationKind;
    let animation = animation.filter(|kind| *kind != AnimationKind::Interpolation);
    let rings_matter = params.show.contains(crate::scene::Element::Gimbal)
        || matches!(
            animation,
            Some(AnimationKind::GimbalLock | AnimationKind::Intrinsic | AnimationKind::Readings)
        );
    if !rings_matter {
        if params.show.contains(crate::scene::Element::Body) {
            let (azimuth, elevation) = crate::scene::view_choice::body_view(params);
            return params.camera.looking_from(azimuth, elevation);
        }
        return params.camera;
    }
    let (azimuth, elevation) = crate::scene::view_choice::gimbal_view(params, animation);
    params.camera.looking_from(azimuth, elevation)
}

fn check_range(
    label: String,
    value: f64,
    low: f64,
    high: f64,
    what: &str,
) -> Result<f64, InputError> {
    if !value.is_finite() || value < low || value > high {
        return Err(InputError::invalid(
            label,
            format!("{} is out of range: {what}", shown_number(value)),
        ));
    }
    Ok(value)
}

impl FigureOptions {
    /// These options with `defaults` filling what they leave out (a scene file's figure
    /// over its shared defaults). The rotation is taken whole from one or the other.
    pub fn over(&self, defaults: &FigureOptions) -> FigureOptions {
        let given = |a: &Option<String>, b: &Option<String>| a.clone().or_else(|| b.clone());
        let rotation_given = self.rotation != RotationArgs::default();
        FigureOptions {
            rotation: if rotation_given {
                self.rotation.clone()
            } else {
                defaults.rotation.clone()
            },
            radians: self.radians.or(defaults.radians),
            size: given(&self.size, &defaults.size),
            scale: self.scale.or(defaults.scale),
            view: given(&self.view, &defaults.view),
            distance: self.distance.or(defaults.distance),
            fov: self.fov.or(defaults.fov),
            ortho: self.ortho.or(defaults.ortho),
            show: given(&self.show, &defaults.show),
            hide: given(&self.hide, &defaults.hide),
            background: given(&self.background, &defaults.background),
            construction: given(&self.construction, &defaults.construction),
            msaa: self.msaa.or(defaults.msaa),
            format: given(&self.format, &defaults.format),
            width: given(&self.width, &defaults.width),
            tikz_standalone: self.tikz_standalone.or(defaults.tikz_standalone),
            animate: given(&self.animate, &defaults.animate),
            frames: self.frames.or(defaults.frames),
            fps: self.fps.or(defaults.fps),
            hold: self.hold.or(defaults.hold),
            loops: self.loops.or(defaults.loops),
            from: given(&self.from, &defaults.from),
            to: given(&self.to, &defaults.to),
            body: given(&self.body, &defaults.body),
            compose: given(&self.compose, &defaults.compose),
            then: given(&self.then, &defaults.then),
            unknown: Default::default(),
        }
    }

    /// Validates everything and builds the figure, naming options as the command line does.
    pub fn resolve(&self) -> Result<FigureSpec, InputError> {
        self.resolve_in(Origin::CommandLine)
    }

    /// Validates everything and builds the figure; errors name the options as typed in
    /// `origin` (`--scale` or `scale`).
    pub fn resolve_in(&self, origin: Origin) -> Result<FigureSpec, InputError> {
        let name = |key: &str| origin.name(key);
        let unit = AngleUnit::from_radians_flag(self.radians.unwrap_or(false));
        let (mut params, warnings) = match self.rotation.text(origin)? {
            None => (Params::default(), Vec::new()),
            Some(text) => {
                let resolved = text.resolve(unit, Some(&name(text.key())))?;
                let params = match resolved.typed {
                    Some(typed) => Params::from_angles(typed.construction, typed.angles),
                    None => Params::from_matrix(resolved.matrix),
                };
                (params, resolved.warnings)
            }
        };
        let spec = |key: &str, text: &Option<String>| {
            text.as_deref()
                .map(|t| super::rotation::resolve_spec(&name(key), t, unit))
                .transpose()
        };
        let (from, to) = (spec("from", &self.from)?, spec("to", &self.to)?);
        if let (Some(to), None) = (to, self.rotation.text(origin)?) {
            params = Params::from_matrix(to);
        }
        let order = self.order(origin, unit, to.is_some())?;
        if let Some(order) = order {
            params = Params::from_matrix(order.ba());
            params.compose = Some(order);
        }
        if let Some(from) = from {
            params.interpolation_from = from;
        }
        params.interpolation_to = to;
        if let Some(text) = &self.construction {
            let construction = text
                .parse::<Construction>()
                .map_err(|e| InputError::invalid(name("construction"), e))?;
            if construction != params.construction {
                params = params.with_construction(construction);
            }
        }
        let scale = check_range(
            name("scale"),
            self.scale.unwrap_or(1.0),
            0.25,
            8.0,
            "give 0.25 to 8",
        )?;
        let (w, h) = match &self.size {
            Some(text) => parse_size(&name("size"), text)?,
            None => DEFAULT_SIZE,
        };
        let (width, height) = (
            (w as f64 * scale).round() as u32,
            (h as f64 * scale).round() as u32,
        );
        if width == 0 || height == 0 {
            return Err(InputError::invalid(
                name("scale"),
                format!("{scale} makes the {w}x{h} image vanish"),
            ));
        }
        let mut camera = Camera::default();
        if let Some(view) = &self.view {
            let [az, el] = parse_numbers::<2>(&name("view"), view, "AZ,EL")?;
            camera.azimuth_deg = az;
            camera.elevation_deg = check_range(
                name("view"),
                el,
                -90.0,
                90.0,
                "the elevation is -90 to 90 degrees",
            )?;
        }
        if let Some(d) = self.distance {
            camera.distance = check_range(
                name("distance"),
                d,
                2.5,
                100.0,
                "the eye must be 2.5 to 100 from the origin, outside the figure",
            )?;
        }
        let fov_deg = check_range(
            name("fov"),
            self.fov.unwrap_or(camera::DEFAULT_FOV_DEG),
            1.0,
            120.0,
            "give 1 to 120 degrees",
        )?;
        camera.projection = if self.ortho.unwrap_or(false) {
            Projection::Orthographic { fov_deg }
        } else {
            Projection::Perspective { fov_deg }
        };
        params.camera = camera;
        let list = |key: &str, text: &str| {
            ElementSet::parse_list(text).map_err(|e| InputError::invalid(name(key), e.to_string()))
        };
        let interpolating = from.is_some() || to.is_some();
        let mut shown = match &self.show {
            Some(text) => list("show", text)?,
            // The two products' frames (and k, when asked for), with the axes to read them.
            None if order.is_some() => ElementSet::parse_list(crate::scene::order::ORDER_ELEMENTS)
                .expect("the order figure's elements are known"),
            // The paths from A to B, alone on the sphere with the axes: the construction's
            // path, spin and k would take their colours and crowd A and B (asked for, they
            // are drawn).
            None if interpolating => ElementSet::parse_list("sphere,grid,axes,labels")
                .expect("the interpolation's elements are known"),
            None => ElementSet::standard(),
        };
        let hidden = match &self.hide {
            Some(text) => list("hide", text)?,
            None => ElementSet::none(),
        };
        if interpolating {
            shown.set(crate::scene::Element::Interpolation, true);
        }
        if let Some(text) = &self.body {
            params.body = text
                .parse::<crate::scene::BodyModel>()
                .map_err(|e| InputError::invalid(name("body"), e))?;
            shown.set(crate::scene::Element::Body, true);
        }
        params.show = shown.without(hidden);
        params.background = match &self.background {
            Some(text) => text
                .parse::<Background>()
                .map_err(|e| InputError::invalid(name("background"), e))?,
            None => Background::White,
        };
        let msaa = self.msaa;
        if let Some(samples) = msaa.filter(|m| ![1, 4].contains(m)) {
            return Err(InputError::invalid(
                name("msaa"),
                format!("{samples} samples: give 1 or 4"),
            ));
        }
        let format = self
            .format
            .as_deref()
            .map(|f| {
                f.parse::<OutputFormat>()
                    .map_err(|e| InputError::invalid(name("format"), e))
            })
            .transpose()?;
        let mut spec = FigureSpec {
            params,
            width,
            height,
            scale: scale as f32,
            msaa,
            format,
            tikz_standalone: self.tikz_standalone.unwrap_or(false),
            print_width: self
                .width
                .as_deref()
                .map(|text| PrintWidth::parse(&name("width"), text))
                .transpose()?,
            animation: self.animation(origin)?,
            warnings,
        };
        if spec.animation.map(|a| a.kind) == Some(crate::scene::AnimationKind::Compose)
            && spec.params.compose.is_none()
        {
            return Err(InputError::invalid(
                name("animate"),
                format!(
                    "compose plays the two orders of {} A {} B: give both",
                    name("compose"),
                    name("then")
                ),
            ));
        }
        if self.view.is_none() {
            spec.params.camera = default_camera(&spec.params, spec.animation.map(|a| a.kind));
        }
        Ok(spec)
    }

    /// `--compose A` and `--then B`, both or neither, as the two rotations; they give the
    /// figure's rotation, so no rotation flag (nor `--to`) goes with them.
    fn order(
        &self,
        origin: Origin,
        unit: AngleUnit,
        to_given: bool,
    ) -> Result<Option<crate::scene::order::Order>, InputError> {
        let name = |key: &str| origin.name(key);
        let (a, b) = match (&self.compose, &self.then) {
            (None, None) => return Ok(None),
            (Some(a), Some(b)) => (a, b),
            (Some(_), None) => {
                return Err(InputError::invalid(
                    name("compose"),
                    format!("goes with {} SPEC, the second rotation", name("then")),
                ));
            }
            (None, Some(_)) => {
                return Err(InputError::invalid(
                    name("then"),
                    format!("goes with {} SPEC, the first rotation", name("compose")),
                ));
            }
        };
        if let Some(text) = self.rotation.text(origin)? {
            return Err(InputError::invalid(
                name("compose"),
                format!(
                    "gives the figure's rotation (B·A): leave out {}",
                    name(text.key())
                ),
            ));
        }
        if to_given {
            return Err(InputError::invalid(
                name("compose"),
                format!(
                    "gives the figure's rotation (B·A): leave out {}",
                    name("to")
                ),
            ));
        }
        let a = super::rotation::resolve_spec(&name("compose"), a, unit)?;
        let b = super::rotation::resolve_spec(&name("then"), b, unit)?;
        Ok(Some(crate::scene::order::Order { a, b }))
    }

    /// `--animate`, `--frames` and `--fps`, checked.
    fn animation(&self, origin: Origin) -> Result<Option<AnimationSpec>, InputError> {
        let Some(kind_name) = &self.animate else {
            for (key, given) in [
                ("frames", self.frames.is_some()),
                ("fps", self.fps.is_some()),
                ("hold", self.hold.is_some()),
                ("loops", self.loops.is_some()),
            ] {
                if given {
                    return Err(InputError::invalid(
                        origin.name(key),
                        format!("goes with {} KIND", origin.name("animate")),
                    ));
                }
            }
            return Ok(None);
        };
        let kind = parse_animation_kind(kind_name)
            .map_err(|e| InputError::invalid(origin.name("animate"), e))?;
        let count = |key: &str, value: Option<i64>, default: u32, high: u32| {
            let value = value.unwrap_or(i64::from(default));
            u32::try_from(value)
                .ok()
                .filter(|v| (1..=high).contains(v))
                .ok_or_else(|| {
                    InputError::invalid(
                        origin.name(key),
                        format!("{value} is out of range: give 1 to {high}"),
                    )
                })
        };
        let hold = self.hold.unwrap_or(DEFAULT_HOLD_SECONDS);
        if !(0.0..=MAX_HOLD_SECONDS).contains(&hold) {
            return Err(InputError::invalid(
                origin.name("hold"),
                format!(
                    "{} is out of range: give 0 to {MAX_HOLD_SECONDS} seconds",
                    crate::shown::shown_number(hold)
                ),
            ));
        }
        let loops = self.loops.unwrap_or(0);
        let loops = u32::try_from(loops)
            .ok()
            .filter(|n| *n <= MAX_FRAMES)
            .ok_or_else(|| {
                InputError::invalid(
                    origin.name("loops"),
                    format!("{loops} is out of range: give 1 to {MAX_FRAMES}, or 0 for ever"),
                )
            })?;
        Ok(Some(AnimationSpec {
            kind,
            frames: count("frames", self.frames, DEFAULT_FRAMES, MAX_FRAMES)?,
            fps: count("fps", self.fps, DEFAULT_FPS, 60)?,
            hold,
            loops,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(f: impl FnOnce(&mut FigureOptions)) -> FigureOptions {
        let mut o = FigureOptions::default();
        f(&mut o);
        o
    }

    #[test]
    fn defaults_are_the_lecture_example() {
        let spec = FigureOptions::default().resolve().unwrap();
        assert_eq!(spec.params, Params::default());
        assert_eq!((spec.width, spec.height, spec.scale), (800, 600, 1.0));
    }

    #[test]
    fn typed_zyz_angles_are_kept_at_gimbal_lock() {
        let spec = options(|o| o.rotation.zyz = Some("30,0,60".into()))
            .resolve()
            .unwrap();
        assert_eq!(spec.params.angles, [30f64, 0.0, 60.0].map(f64::to_radians));
        let spec = options(|o| o.rotation.zyx = Some("30,90,60".into()))
            .resolve()
            .unwrap();
        assert_eq!(spec.params.construction, Construction::Zyx);
        assert_eq!(spec.params.angles, [30f64, 90.0, 60.0].map(f64::to_radians));
        let spec = options(|o| {
            o.rotation.zyx = Some("30,20,60".into());
            o.construction = Some("zyz".into());
        })
        .resolve()
        .unwrap();
        assert_eq!(spec.params.construction, Construction::Zyz);
    }

    #[test]
    fn scale_multiplies_the_size() {
        let spec = options(|o| {
            o.size = Some("400x300".into());
            o.scale = Some(2.0);
        })
        .resolve()
        .unwrap();
        assert_eq!((spec.width, spec.height), (800, 600));
    }

    #[test]
    fn bad_values_name_their_flag() {
        let err = |f: fn(&mut FigureOptions)| options(f).resolve().unwrap_err().to_string();
        assert!(
            err(|o| o.size = Some("0x600".into())).starts_with("--size: '0x600' has a zero side")
        );
        assert!(err(|o| o.size = Some("big".into())).starts_with("--size:"));
        assert!(err(|o| o.scale = Some(0.0)).starts_with("--scale:"));
        assert!(err(|o| o.scale = Some(f64::NAN)).starts_with("--scale:"));
        assert!(err(|o| o.view = Some("10".into())).starts_with("--view:"));
        assert!(err(|o| o.view = Some("10,95".into())).starts_with("--view:"));
        assert!(err(|o| o.distance = Some(1.0)).starts_with("--distance:"));
        assert!(err(|o| o.fov = Some(180.0)).starts_with("--fov:"));
        assert!(
            err(|o| o.show = Some("sphere,bogus".into()))
                .starts_with("--show: unknown element 'bogus'")
        );
        assert!(
            err(|o| o.hide = Some("nope".into())).starts_with("--hide: unknown element 'nope'")
        );
        // The bad name is part of a --show entry, but it is --hide's.
        assert!(
            err(|o| {
                o.show = Some("sphere,frame".into());
                o.hide = Some("fram".into());
            })
            .starts_with("--hide: unknown element 'fram'")
        );
        assert!(
            err(|o| o.view = Some("25,1e308".into())).starts_with("--view: 1e308 is out of range"),
            "{}",
            err(|o| o.view = Some("25,1e308".into()))
        );
        assert!(err(|o| o.background = Some("pink".into())).starts_with("--background:"));
        assert!(err(|o| o.construction = Some("xyz".into())).starts_with("--construction:"));
        assert!(err(|o| o.msaa = Some(3)).starts_with("--msaa:"));
        assert!(err(|o| o.rotation.zyx = Some("1,2".into())).starts_with("--zyx:"));
        assert_eq!(
            err(|o| o.format = Some("jpg".into())),
            "--format: unknown format 'jpg' (known: png, svg, pdf, tikz, gif)"
        );
        assert!(
            err(|o| o.animate = Some("spin".into()))
                .starts_with("--animate: unknown animation 'spin'")
        );
        assert!(err(|o| o.frames = Some(10)).starts_with("--frames: goes with --animate"));
        let animated = |frames: Option<i64>, fps: Option<i64>| {
            options(|o| {
                o.animate = Some("construction".into());
                o.frames = frames;
                o.fps = fps;
            })
            .resolve()
            .map_err(|e| e.to_string())
        };
        assert_eq!(
            animated(Some(0), None).unwrap_err(),
            "--frames: 0 is out of range: give 1 to 1000"
        );
        assert!(
            animated(Some(1001), None)
                .unwrap_err()
                .starts_with("--frames:")
        );
        assert!(animated(None, Some(0)).unwrap_err().starts_with("--fps:"));
        assert!(animated(None, Some(61)).unwrap_err().starts_with("--fps:"));
        assert!(animated(Some(1000), Some(60)).is_ok());
    }

    #[test]
    fn the_format_follows_the_flag_then_the_extension() {
        use std::path::Path;
        let spec = FigureOptions::default().resolve().unwrap();
        assert_eq!(
            spec.format_for(Path::new("f.svg"), Origin::CommandLine),
            Ok(OutputFormat::Svg)
        );
        assert!(
            spec.format_for(Path::new("f.jpg"), Origin::CommandLine)
                .unwrap_err()
                .to_string()
                .starts_with("-o: unknown extension '.jpg'")
        );
        let spec = options(|o| o.format = Some("tikz".into()))
            .resolve()
            .unwrap();
        assert_eq!(
            spec.format_for(Path::new("f.png"), Origin::CommandLine),
            Ok(OutputFormat::Tikz)
        );
        let spec = options(|o| o.animate = Some("euler-turn".into()))
            .resolve()
            .unwrap();
        assert_eq!(
            spec.format_for(Path::new("f.gif"), Origin::CommandLine),
            Ok(OutputFormat::Gif)
        );
        assert!(
            spec.format_for(Path::new("f.pdf"), Origin::CommandLine)
                .unwrap_err()
                .to_string()
                .starts_with("--animate: an animation is written as PNG (APNG) or GIF, not pdf")
        );
        let spec = options(|o| o.tikz_standalone = Some(true))
            .resolve()
            .unwrap();
        assert!(
            spec.format_for(Path::new("f.tex"), Origin::CommandLine)
                .is_ok()
        );
        assert!(
            spec.format_for(Path::new("f.svg"), Origin::CommandLine)
                .unwrap_err()
                .to_string()
                .starts_with("--tikz-standalone:")
        );
    }

    #[test]
    fn scene_files_name_keys_without_dashes() {
        let o = options(|o| {
            o.scale = Some(9.0);
        });
        assert_eq!(
            o.resolve_in(Origin::SceneFile).unwrap_err().to_string(),
            "scale: 9 is out of range: give 0.25 to 8"
        );
        let o = options(|o| o.frames = Some(3));
        assert_eq!(
            o.resolve_in(Origin::SceneFile).unwrap_err().to_string(),
            "frames: goes with animate KIND"
        );
    }

    #[test]
    fn figure_options_fall_back_to_defaults() {
        let defaults = options(|o| {
            o.size = Some("640x480".into());
            o.rotation.zyz = Some("10,20,30".into());
            o.ortho = Some(true);
        });
        let figure = options(|o| {
            o.rotation.zyx = Some("1,2,3".into());
            o.ortho = Some(false);
        });
        let merged = figure.over(&defaults);
        assert_eq!(merged.size.as_deref(), Some("640x480"));
        assert_eq!(merged.rotation.zyz, None);
        assert_eq!(merged.rotation.zyx.as_deref(), Some("1,2,3"));
        assert_eq!(merged.ortho, Some(false));
    }
}
