//! TikZ: the projected figure as a `tikzpicture` to `\input` into a LaTeX document whose
//! preamble has `\usepackage{tikz}` (and `amsmath`): coordinates in cm (a pixel is 1/96 in,
//! 0.75 bp, as in the SVG and PDF), colours defined once with `\definecolor`, every label LaTeX
//! math so it is set in the document's font. `standalone` wraps it in a whole document.

use super::figure::Provenance;
use crate::projected::{Projected, Shape, ShapeKind, Text};
use crate::scene::Rgba;
use crate::scene::palette::srgb_hex;
use std::collections::BTreeSet;
use std::fmt::Write;

/// Centimetres per pixel: 96 pixels to the inch, as in the SVG and the PDF.
const CM_PER_PIXEL: f64 = 2.54 / 96.0;
/// Big (PostScript) points per pixel, the PDF's unit.
const BP_PER_PIXEL: f64 = 0.75;
const SPHERE_FADING: &str = "eulerlabspherefading";

fn number(value: f64) -> String {
    super::decimal(value, 2)
}

/// Pixels as centimetres, to 1/10000 cm (0.004 px), so a page of the figure's size
/// rasterises to the PNG's size.
fn cm(pixels: f64) -> String {
    super::decimal(pixels * CM_PER_PIXEL, 4)
}

fn pt(pixels: f64) -> String {
    format!("{}bp", number(pixels * BP_PER_PIXEL))
}

fn color_name(c: Rgba) -> String {
    format!("el{}", srgb_hex(c))
}

/// A point of the image (y down) in the picture's coordinates (y up).
fn at(figure: &Projected, p: [f64; 2]) -> String {
    format!("({},{})", cm(p[0]), cm(figure.height - p[1]))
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

fn colors(figure: &Projected) -> BTreeSet<String> {
    let mut set = BTreeSet::new();
    set.insert(srgb_hex(figure.background));
    for shape in &figure.shapes {
        set.insert(srgb_hex(shape.color));
    }
    for text in &figure.texts {
        set.insert(srgb_hex(text.color));
        set.insert(srgb_hex(text.halo));
    }
    set
}

fn shape_command(figure: &Projected, shape: &Shape) -> String {
    let color = color_name(shape.color);
    match &shape.kind {
        ShapeKind::Stroke {
            points,
            width,
            dash,
        } => {
            let mut style = format!("{color}, line width={}", pt(*width));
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
            "\\fill[{color}{}] {} -- cycle;",
            opacity_key("fill opacity", shape.color[3]),
            path(figure, points)
        ),
        ShapeKind::Disc { center, radius } => format!(
            "\\fill[{color}{}] {} circle[radius={}];",
            opacity_key("fill opacity", shape.color[3]),
            at(figure, *center),
            pt(*radius)
        ),
        ShapeKind::Sphere { outline, .. } => format!(
            "\\fill[{color}, path fading={SPHERE_FADING}] {} -- cycle;",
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

fn text_command(figure: &Projected, text: &Text) -> String {
    let halo = format!(
        "fill={}, fill opacity={}, text opacity={}",
        color_name(text.halo),
        number(f64::from(text.halo[3])),
        number(f64::from(text.color[3]))
    );
    if text.caption {
        format!(
            "\\node[anchor=base west, inner sep=1pt, font=\\small, text={}, {halo}] at {} {{{}}};",
            color_name(text.color),
            at(figure, [text.rect.min[0], text.baseline]),
            latex(&text.text, false)
        )
    } else {
        format!(
            "\\node[anchor=center, inner sep=1pt, rounded corners=1pt, text={}, {halo}] at {} {{{}}};",
            color_name(text.color),
            at(figure, text.rect.center()),
            latex(&text.text, true)
        )
    }
}

/// The figure as a `tikzpicture`; `standalone` wraps it in a whole `standalone` document.
/// The provenance goes at the top as TeX comments.
pub fn tikz_picture(figure: &Projected, provenance: &Provenance, standalone: bool) -> String {
    let mut out = String::new();
    writeln!(
        out,
        "% {}: \\input this file after \\usepackage{{tikz}}",
        provenance.software
    )
    .ok();
    writeln!(out, "% {}", super::png::ascii_json(&provenance.params)).ok();
    if standalone {
        out.push_str(
            "\\documentclass[tikz,border=0pt]{standalone}\n\\usepackage{amsmath}\n\\begin{document}\n",
        );
    }
    // Outside the picture each line ends in '%', so that \\input adds no spaces.
    for hex in colors(figure) {
        writeln!(out, "\\definecolor{{el{hex}}}{{HTML}}{{{hex}}}%").ok();
    }
    for fading in figure.shapes.iter().filter_map(sphere_fading) {
        out.push_str(&fading);
    }
    // The box rounded down: TeX's rounding must not make the page a pixel wider.
    let inside = |pixels: f64| super::decimal((pixels * CM_PER_PIXEL * 1e4).floor() / 1e4, 4);
    let (w, h) = (inside(figure.width), inside(figure.height));
    writeln!(
        out,
        "\\begin{{tikzpicture}}[line join=round, line cap=round]"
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
            "\\fill[{}] (0,0) rectangle ({w},{h});",
            color_name(figure.background)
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
        writeln!(out, "{}", shape_command(figure, shape)).ok();
    }
    if !figure.texts.is_empty() {
        writeln!(out, "% labels").ok();
    }
    for text in &figure.texts {
        writeln!(out, "{}", text_command(figure, text)).ok();
    }
    out.push_str("\\end{tikzpicture}%\n");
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
    fn a_picture_defines_each_colour_once_and_is_in_cm() {
        let tex = tikz_picture(
            &crate::projected::lecture_example(),
            &Provenance::for_tests("{\"θ\": 1}"),
            false,
        );
        assert!(tex.contains("\\begin{tikzpicture}") && tex.ends_with("\\end{tikzpicture}%\n"));
        let defined: Vec<&str> = tex
            .lines()
            .filter(|l| l.starts_with("\\definecolor"))
            .collect();
        let unique: BTreeSet<&&str> = defined.iter().collect();
        assert_eq!(defined.len(), unique.len());
        assert!(tex.contains("\\definecolor{elD55E00}{HTML}{D55E00}"));
        // 800 px at 96 to the inch is 21.17 cm.
        assert!(
            tex.contains("rectangle (21.1666,15.875)"),
            "{}",
            &tex[..600]
        );
        assert!(tex.contains("{$\\theta = 45^\\circ$}"));
        assert!(!tex.contains("documentclass"));
        assert!(tex.is_ascii(), "pdflatex reads ASCII");
    }
}
