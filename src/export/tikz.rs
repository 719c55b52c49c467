//! TikZ: the projected figure as a `tikzpicture` to `\input` into a LaTeX document whose
//! preamble has `\usepackage{tikz}` (and `amsmath`). Its width is the document's
//! `\eulerlabwidth` (else `\linewidth`), or one given: coordinates are the PNG's pixels in a
//! unit computed from that width, while text keeps the document's font and size and lines
//! and markers keep their printed weight in bp (a pixel at 96 px/in, 0.75 bp), as text does.
//! Colours are named by meaning (`eulerlab-theta`) with `\providecolor`, so a document's own
//! definition wins; every label is LaTeX math. `standalone` wraps it in a whole document.

use super::color_names::{ColorRef, Namer};
use super::provenance::Provenance;
use crate::input::print_width::PrintWidth;
use crate::projected::{Projected, Shape, ShapeKind, Text};
use crate::scene::palette::srgb_hex;
use std::collections::BTreeSet;
use std::fmt::Write;

/// Big (PostScript) points per pixel, the PDF's unit.
const BP_PER_PIXEL: f64 = 0.75;
const SPHERE_FADING: &str = "eulerlabspherefading";

/// How wide the picture is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TikzWidth {
    /// The document's `\eulerlabwidth` if it defines one, else `\linewidth`.
    Column,
    /// The PNG's size at 96 px/in (a standalone page, a worksheet's figure).
    Natural,
    /// A width given (`--width`), whatever the document says.
    Fixed(PrintWidth),
}

impl TikzWidth {
    /// `--width` if given, else the natural size for a standalone document (which has no
    /// column), else the column's.
    pub fn for_figure(width: Option<PrintWidth>, standalone: bool) -> TikzWidth {
        match (width, standalone) {
            (Some(width), _) => TikzWidth::Fixed(width),
            (None, true) => TikzWidth::Natural,
            (None, false) => TikzWidth::Column,
        }
    }
}

fn number(value: f64) -> String {
    super::decimal(value, 2)
}

fn pt(pixels: f64) -> String {
    format!("{}bp", number(pixels * BP_PER_PIXEL))
}

/// A point of the image (y down) in the picture's coordinates (y up), in pixels.
fn at(figure: &Projected, p: [f64; 2]) -> String {
    format!("({},{})", number(p[0]), number(figure.height - p[1]))
}

fn path(figure: &Projected, points: &[[f64; 2]]) -> String {
    points
        .iter()
        .map(|p| at(figure, *p))
        .collect::<Vec<_>>()
        .join(" -- ")
}

fn opacity_key(key: &str, alpha: f32) -> String {
    if alpha < 1.0 {
        format!(", {key}={}", number(f64::from(alpha)))
    } else {
        String::new()
    }
}

/// The label's text as LaTeX: Greek letters, degrees, the minus sign and ᵀ as math; the
/// vectors k, n, o, a in bold. `math` sets the whole text as math (a label); otherwise it
/// is running text with math where it needs it (a caption).
pub fn latex(text: &str, math: bool) -> String {
    let mut out = String::new();
    if math && ["k", "n", "o", "a"].contains(&text) {
        return format!("$\\mathbf{{{text}}}$");
    }
    let symbol = |c: char| -> Option<&'static str> {
        Some(match c {
            'θ' => "\\theta",
            'ₖ' => "_k",
            'ₜ' => "_t",
            'φ' | 'ϕ' => "\\phi",
            'ψ' => "\\psi",
            '°' => "^\\circ",
            '−' => "-",
            'ᵀ' => "^{\\mathsf{T}}",
            '‖' => "\\|",
            '≤' => "\\le",
            '±' => "\\pm",
            '′' => "^{\\prime}",
            _ => return None,
        })
    };
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if math {
            match symbol(c) {
                Some(s) => {
                    out.push_str(s);
                    if s.starts_with('\\') && chars.peek().is_some_and(|n| n.is_alphabetic()) {
                        out.push(' ');
                    }
                }
                None => match c {
                    '^' if chars.peek() == Some(&'T') => {
                        chars.next();
                        out.push_str("^{\\mathsf{T}}");
                    }
                    _ => escape_into(&mut out, c, true),
                },
            }
        } else if let Some(s) = symbol(c) {
            write!(out, "${s}$").ok();
        } else if c == '^' && chars.peek() == Some(&'T') {
            chars.next();
            out.push_str("$^{\\mathsf{T}}$");
        } else {
            escape_into(&mut out, c, false);
        }
    }
    if math { format!("${out}$") } else { out }
}

fn escape_into(out: &mut String, c: char, math: bool) {
    match c {
        '#' | '$' | '%' | '&' | '_' | '{' | '}' => {
            out.push('\\');
            out.push(c);
        }
        '~' => out.push_str("\\textasciitilde{}"),
        '^' => out.push_str(if math {
            "\\hat{}"
        } else {
            "\\textasciicircum{}"
        }),
        '\\' => out.push_str(if math {
            "\\backslash "
        } else {
            "\\textbackslash{}"
        }),
        c if c.is_ascii() => out.push(c),
        // Anything else the labels might hold: dropped rather than break the document.
        _ => out.push('?'),
    }
}

/// Every colour the figure uses, as a document names it.
fn colors(figure: &Projected, namer: &Namer) -> Vec<ColorRef> {
    let mut used = vec![namer.plain(figure.background)];
    used.extend(figure.shapes.iter().map(|s| namer.shape(s)));
    for text in &figure.texts {
        used.push(namer.text(text.color));
        used.push(namer.plain(text.halo));
    }
    used
}

/// The definitions: every named colour (so the document may use them too), then each
/// colour no name explains; `\providecolor` leaves a colour the document defined alone.
fn color_definitions(figure: &Projected, namer: &Namer) -> String {
    let mut out = String::new();
    for named in namer.named() {
        writeln!(
            out,
            "\\providecolor{{{}}}{{HTML}}{{{}}}% {}",
            named.name,
            srgb_hex(named.color),
            latex(named.meaning, false)
        )
        .ok();
    }
    let own: BTreeSet<(String, String)> = colors(figure, namer)
        .into_iter()
        .filter_map(|c| Some((c.xcolor(), c.own_hex()?.to_string())))
        .collect();
    for (name, hex) in own {
        writeln!(out, "\\providecolor{{{name}}}{{HTML}}{{{hex}}}%").ok();
    }
    out
}

fn shape_command(figure: &Projected, namer: &Namer, shape: &Shape) -> String {
    let color = namer.shape(shape).xcolor();
    match &shape.kind {
        ShapeKind::Stroke {
            points,
            width,
            dash,
        } => {
            let mut style = format!("draw={color}, line width={}", pt(*width));
            style += &opacity_key("draw opacity", shape.color[3]);
            if let Some(d) = dash {
                write!(
                    style,
                    ", line cap=butt, dash pattern=on {0} off {0}, dash phase={1}",
                    pt(d.length),
                    pt(d.offset)
                )
                .ok();
            }
            format!("\\draw[{style}] {};", path(figure, points))
        }
        ShapeKind::Polygon { points } => format!(
            "\\fill[fill={color}{}] {} -- cycle;",
            opacity_key("fill opacity", shape.color[3]),
            path(figure, points)
        ),
        ShapeKind::Disc { center, radius } => format!(
            "\\fill[fill={color}{}] {} circle[radius={}];",
            opacity_key("fill opacity", shape.color[3]),
            at(figure, *center),
            pt(*radius)
        ),
        ShapeKind::Sphere { outline, .. } => format!(
            "\\fill[fill={color}, path fading={SPHERE_FADING}] {} -- cycle;",
            path(figure, outline)
        ),
    }
}

/// The sphere's opacity, centre to rim, as a pgf fading (white opaque, black transparent)
/// over the disc's box: a radial shading is 100 bp wide, its circle 50 bp in radius.
fn sphere_fading(shape: &Shape) -> Option<String> {
    let ShapeKind::Sphere { stops, .. } = &shape.kind else {
        return None;
    };
    let colors: Vec<String> = stops
        .iter()
        .map(|s| {
            format!(
                "color({}bp)=(pgftransparent!{})",
                number(s.offset * 50.0),
                number(f64::from(100.0 - s.color[3] * 100.0))
            )
        })
        .collect();
    Some(format!(
        "\\pgfdeclareradialshading{{{SPHERE_FADING}shading}}{{\\pgfpointorigin}}{{{}; color(100bp)=(pgftransparent!{})}}%\n\\pgfdeclarefading{{{SPHERE_FADING}}}{{\\pgfuseshading{{{SPHERE_FADING}shading}}}}%\n",
        colors.join("; "),
        number(f64::from(100.0 - stops.last()?.color[3] * 100.0)),
    ))
}

fn text_command(figure: &Projected, namer: &Namer, text: &Text) -> String {
    let color = namer.text(text.color).xcolor();
    let halo = format!(
        "fill={}, fill opacity={}, text opacity={}",
        namer.plain(text.halo).xcolor(),
        number(f64::from(text.halo[3])),
        number(f64::from(text.color[3]))
    );
    if text.caption {
        // In the document's size a caption may be wider than a figure set narrow: it wraps
        // within the figure's width, its margins kept.
        let room = (figure.width - 2.0 * text.rect.min[0]).max(1.0);
        format!(
            "\\node[anchor=base west, inner sep=1pt, font=\\small, text width={}*\\eulerlabunit, align=left, text={color}, {halo}] at {} {{{}}};",
            number(room),
            at(figure, [text.rect.min[0], text.baseline]),
            latex(&text.text, false)
        )
    } else {
        format!(
            "\\node[anchor=center, inner sep=1pt, rounded corners=1pt, text={color}, {halo}] at {} {{{}}};",
            at(figure, text.rect.center()),
            latex(&text.text, true)
        )
    }
}

/// The TeX that sets `\eulerlabunit`, a pixel of the figure, from the width it is set at:
/// the width divided by the pixels across, rounded down by TeX (to 1 sp, so 800 pixels
/// lose at most 0.013 pt), so the picture is never wider than asked.
fn unit_definition(figure: &Projected, width: TikzWidth) -> String {
    let mut out = String::new();
    match width {
        // A length allocated in a group and set there is 0pt outside it: the column's then.
        TikzWidth::Column => out.push_str(
            "\\ifdefined\\eulerlabwidth\\dimen0=\\eulerlabwidth\\relax\\else\\dimen0=\\linewidth\\fi%\n\\ifdim\\dimen0>0pt\\else\\dimen0=\\linewidth\\fi%\n",
        ),
        TikzWidth::Natural => {
            let bp = super::decimal(figure.width * BP_PER_PIXEL, 4);
            writeln!(out, "\\dimen0={bp}bp\\relax%").ok();
        }
        TikzWidth::Fixed(width) => {
            writeln!(out, "\\dimen0={}\\relax%", width.tex()).ok();
        }
    }
    writeln!(
        out,
        "\\divide\\dimen0 by {}\\relax%\n\\edef\\eulerlabunit{{\\the\\dimen0}}%",
        figure.width.round().max(1.0)
    )
    .ok();
    out
}

/// The figure as a `tikzpicture` set `width` wide; `standalone` wraps it in a whole
/// `standalone` document. The provenance goes at the top as TeX comments, the figure's
/// description (for `\includegraphics[alt={…}]` or the like) as one `% Description: `
/// line: in UTF-8, the one line of the file that is not ASCII, which is safe since TeX drops a
/// comment's bytes as it reads them, before any catcode or inputenc sees them.
pub fn tikz_picture(
    figure: &Projected,
    provenance: &Provenance,
    standalone: bool,
    width: TikzWidth,
) -> String {
    let namer = Namer::for_figure(figure);
    let mut out = String::new();
    writeln!(
        out,
        "% {}: \\input this file after \\usepackage{{tikz}}",
        provenance.software
    )
    .ok();
    writeln!(out, "% {}", super::png::ascii_json(&provenance.params)).ok();
    if let Some(description) = &provenance.description {
        writeln!(
            out,
            "% Description: {}",
            description.text.replace('\n', " ")
        )
        .ok();
    }
    if standalone {
        out.push_str(
            "\\documentclass[tikz,border=0pt]{standalone}\n\\usepackage{amsmath}\n\\begin{document}\n",
        );
    }
    // Outside the picture each line ends in '%', so that \\input adds no spaces.
    out.push_str(&color_definitions(figure, &namer));
    for fading in figure.shapes.iter().filter_map(sphere_fading) {
        out.push_str(&fading);
    }
    // A figure as wide as the column that starts a paragraph takes no indent (else it is
    // \parindent too wide); inside a paragraph or a centred float \noindent does nothing.
    // The group keeps \dimen0 and the unit to this figure.
    out.push_str("\\noindent\\begingroup%\n");
    out.push_str(&unit_definition(figure, width));
    let (w, h) = (number(figure.width), number(figure.height));
    writeln!(
        out,
        "\\begin{{tikzpicture}}[x=\\eulerlabunit, y=\\eulerlabunit, line join=round, line cap=round]"
    )
    .ok();
    writeln!(
        out,
        "\\path[use as bounding box] (0,0) rectangle ({w},{h});"
    )
    .ok();
    if figure.background[3] > 0.0 {
        writeln!(
            out,
            "\\fill[fill={}] (0,0) rectangle ({w},{h});",
            namer.plain(figure.background).xcolor()
        )
        .ok();
    }
    let mut group = None;
    for shape in &figure.shapes {
        let id = (shape.element, shape.behind_sphere);
        if group != Some(id) {
            let place = if shape.behind_sphere {
                ", behind the sphere"
            } else {
                ""
            };
            writeln!(out, "% {}{place}", shape.element.name()).ok();
            group = Some(id);
        }
        writeln!(out, "{}", shape_command(figure, &namer, shape)).ok();
    }
    if !figure.texts.is_empty() {
        writeln!(out, "% labels").ok();
    }
    for text in &figure.texts {
        writeln!(out, "{}", text_command(figure, &namer, text)).ok();
    }
    out.push_str("\\end{tikzpicture}%\n\\endgroup%\n");
    if standalone {
        out.push_str("\\end{document}\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_become_latex_math() {
        assert_eq!(latex("θ = 45°", true), "$\\theta = 45^\\circ$");
        assert_eq!(latex("φ = 30°", true), "$\\phi = 30^\\circ$");
        assert_eq!(latex("Q", true), "$Q$");
        assert_eq!(latex("n′", true), "$n^{\\prime}$", "a ghost frame's label");
        assert_eq!(latex("k", true), "$\\mathbf{k}$");
        assert_eq!(
            latex("only φ − ψ = 10° is fixed; k k^T & 50%", false),
            "only $\\phi$ $-$ $\\psi$ = 10$^\\circ$ is fixed; k k$^{\\mathsf{T}}$ \\& 50\\%"
        );
    }

    #[test]
    fn a_picture_names_its_colours_once_and_fits_the_column() {
        let picture = |width| {
            tikz_picture(
                &crate::projected::lecture_example(),
                &Provenance::for_tests("{\"θ\": 1}"),
                false,
                width,
            )
        };
        let tex = picture(TikzWidth::Column);
        assert!(tex.contains("\\begin{tikzpicture}") && tex.ends_with("\\endgroup%\n"));
        let defined: Vec<&str> = tex
            .lines()
            .filter(|l| l.starts_with("\\providecolor"))
            .collect();
        let unique: BTreeSet<&&str> = defined.iter().collect();
        assert_eq!(defined.len(), unique.len());
        assert!(
            !tex.contains("\\definecolor"),
            "a document's own colours win"
        );
        assert!(tex.contains("\\providecolor{eulerlab-x}{HTML}{D55E00}"));
        assert!(tex.contains("draw=eulerlab-theta,"));
        // The unit is a pixel of the column's width, or the width given.
        assert!(tex.contains("\\dimen0=\\eulerlabwidth\\relax\\else\\dimen0=\\linewidth"));
        assert!(tex.contains("\\divide\\dimen0 by 800"));
        assert!(tex.contains("rectangle (800,600)"), "{}", &tex[..600]);
        let width = crate::input::print_width::PrintWidth::parse("--width", "8cm").unwrap();
        assert!(picture(TikzWidth::Fixed(width)).contains("\\dimen0=8cm\\relax"));
        assert!(picture(TikzWidth::Natural).contains("\\dimen0=600bp\\relax"));
        assert!(tex.contains("{$\\theta = 45^\\circ$}"));
        assert!(!tex.contains("documentclass"));
        assert!(tex.is_ascii(), "pdflatex reads ASCII");
    }
}
