//! SVG: the projected figure as an SVG document, every element in a `<g>` named as `--show`
//! names it (what the sphere covers in `NAME-behind-sphere`, both with `class="NAME"`), so
//! it can be restyled in Inkscape; text as `<text>`.

use super::color_names::Namer;
use super::provenance::Provenance;
use crate::input::print_width::PrintWidth;
use crate::projected::font::FONT_FAMILY;
use crate::projected::{Projected, Shape, ShapeKind, Text};
use crate::scene::palette::srgb_hex;
use crate::scene::{Element, Rgba};
use svg::node::element::path::Data;
use svg::node::element::{
    Circle, Definitions, Description, Group, Path, Polygon, RadialGradient, Rectangle, Stop,
    Text as SvgText, Title,
};
use svg::{Document, Node};

/// A number for SVG: two decimals at most (a hundredth of a pixel).
fn number(value: f64) -> String {
    super::decimal(value, 2)
}

/// A coordinate rounded to a hundredth of a pixel, for path data.
fn hundredths(value: f64) -> f32 {
    ((value * 100.0).round() / 100.0) as f32
}

fn points(points: &[[f64; 2]]) -> String {
    points
        .iter()
        .map(|p| format!("{},{}", number(p[0]), number(p[1])))
        .collect::<Vec<_>>()
        .join(" ")
}

fn hex(color: Rgba) -> String {
    format!("#{}", srgb_hex(color))
}

fn with_fill<T: svg::Node>(mut node: T, color: Rgba) -> T {
    node.assign("fill", hex(color));
    if color[3] < 1.0 {
        node.assign("fill-opacity", number(f64::from(color[3])));
    }
    node
}

const SPHERE_GRADIENT: &str = "sphere-shading";

/// `node` of the class `class`, if it has one.
fn classed<T: svg::Node>(mut node: T, class: Option<&str>) -> T {
    if let Some(class) = class {
        node.assign("class", class);
    }
    node
}

/// A shape as SVG, of the class of its colour's name.
fn shape_node(shape: &Shape, class: Option<&str>) -> Box<dyn svg::Node> {
    match &shape.kind {
        ShapeKind::Stroke {
            points: line,
            width,
            dash,
        } => {
            let mut data = Data::new();
            for (i, p) in line.iter().enumerate() {
                let at = (hundredths(p[0]), hundredths(p[1]));
                data = if i == 0 {
                    data.move_to(at)
                } else {
                    data.line_to(at)
                };
            }
            let mut path = Path::new()
                .set("d", data)
                .set("fill", "none")
                .set("stroke", hex(shape.color))
                .set("stroke-width", number(*width))
                .set("stroke-linejoin", "round")
                .set(
                    "stroke-linecap",
                    if dash.is_some() { "butt" } else { "round" },
                );
            if shape.color[3] < 1.0 {
                path = path.set("stroke-opacity", number(f64::from(shape.color[3])));
            }
            if let Some(dash) = dash {
                path = path
                    .set("stroke-dasharray", format!("{0} {0}", number(dash.length)))
                    .set("stroke-dashoffset", number(dash.offset));
            }
            Box::new(classed(path, class))
        }
        ShapeKind::Polygon { points: hull } => Box::new(classed(
            with_fill(Polygon::new().set("points", points(hull)), shape.color),
            class,
        )),
        ShapeKind::Disc { center, radius } => Box::new(classed(
            with_fill(
                Circle::new()
                    .set("cx", number(center[0]))
                    .set("cy", number(center[1]))
                    .set("r", number(*radius)),
                shape.color,
            ),
            class,
        )),
        ShapeKind::Sphere { outline, .. } => Box::new(classed(
            Polygon::new()
                .set("points", points(outline))
                .set("fill", format!("url(#{SPHERE_GRADIENT})")),
            class,
        )),
    }
}

fn gradient(shape: &Shape) -> Option<RadialGradient> {
    let ShapeKind::Sphere {
        center,
        radius,
        stops,
        ..
    } = &shape.kind
    else {
        return None;
    };
    let mut gradient = RadialGradient::new()
        .set("id", SPHERE_GRADIENT)
        .set("gradientUnits", "userSpaceOnUse")
        .set("cx", number(center[0]))
        .set("cy", number(center[1]))
        .set("r", number(*radius));
    for stop in stops {
        gradient = gradient.add(
            Stop::new()
                .set("offset", number(stop.offset))
                .set("stop-color", hex(stop.color))
                .set("stop-opacity", number(f64::from(stop.color[3]))),
        );
    }
    Some(gradient)
}

/// A label's text as SVG content: its symbols in `<tspan font-style="italic">`, written on
/// one line (a line break between spans would show as a space).
fn styled_content(text: &Text) -> String {
    let mut out = String::new();
    for (run, italic) in crate::projected::symbols::italic_runs(&text.text, text.caption) {
        let escaped = run
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        if italic {
            out.push_str(&format!("<tspan font-style=\"italic\">{escaped}</tspan>"));
        } else {
            out.push_str(&escaped);
        }
    }
    out
}

fn text_node(text: &Text) -> SvgText {
    let [x, y] = text.start();
    let mut node = SvgText::new(String::new())
        .add(svg::node::Blob::new(styled_content(text)))
        .set("x", number(x))
        .set("y", number(y))
        .set("font-size", number(text.size))
        .set("stroke", hex(text.halo))
        .set("stroke-opacity", number(f64::from(text.halo[3])))
        .set("stroke-width", number(text.halo_width))
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
        .set("class", text.element.name());
    node = with_fill(node, text.color);
    node
}

/// The group id of a run of shapes.
fn group_id(shape: &Shape) -> String {
    if shape.element == Element::Labels {
        // The labels' own group holds their texts: their leader lines get one of theirs.
        "leader-lines".to_string()
    } else if shape.behind_sphere {
        format!("{}-behind-sphere", shape.element.name())
    } else {
        shape.element.name().to_string()
    }
}

/// The ids of the SVG's `<title>` and `<desc>`, which the root's `aria-labelledby` names.
pub const TITLE_ID: &str = "figure-title";
pub const DESC_ID: &str = "figure-desc";

/// The figure as an SVG document (`role="img"`): the figure's title and description first,
/// as `<title>` and `<desc>` (the program's name as the title when it has none), then the
/// program and the parameters (JSON) in `<metadata>`; `width` (else its pixels) is its
/// printed width, the viewBox its pixels.
pub fn svg_document(
    figure: &Projected,
    provenance: &Provenance,
    width: Option<PrintWidth>,
) -> String {
    let (w, h) = (figure.width, figure.height);
    let (print_w, print_h) = match width {
        Some(width) => (width.css(1.0), width.css(h / w)),
        None => (number(w), number(h)),
    };
    let mut document = Document::new()
        .set("width", print_w)
        .set("height", print_h)
        .set("viewBox", format!("0 0 {} {}", number(w), number(h)))
        .set("role", "img");
    match &provenance.description {
        Some(description) => {
            document = document
                .set("aria-labelledby", format!("{TITLE_ID} {DESC_ID}"))
                .add(Title::new(description.title.clone()).set("id", TITLE_ID))
                .add(
                    Description::new()
                        .set("id", DESC_ID)
                        .add(svg::node::Text::new(description.text.clone())),
                );
        }
        None => {
            document = document
                .set("aria-labelledby", TITLE_ID)
                .add(Title::new(provenance.software.clone()).set("id", TITLE_ID));
        }
    }
    let mut metadata = svg::node::element::Element::new("metadata");
    metadata.assign("id", "eulerlab-provenance");
    metadata.append(svg::node::Text::new(format!(
        "{}\n{}",
        provenance.software, provenance.params
    )));
    document = document.add(metadata);
    let mut definitions = Definitions::new();
    for gradient in figure.shapes.iter().filter_map(gradient) {
        definitions = definitions.add(gradient);
    }
    document = document.add(definitions);
    if figure.background[3] > 0.0 {
        document = document.add(with_fill(
            Rectangle::new()
                .set("id", "background")
                .set("class", "eulerlab-background")
                .set("width", number(w))
                .set("height", number(h)),
            figure.background,
        ));
    }
    // Each shape and label is of the class of the colour it is drawn in (`eulerlab-theta`),
    // so a stylesheet can restyle a colour; the attributes keep the colours without one.
    let namer = Namer::for_figure(figure);
    let mut current: Option<(String, Group)> = None;
    for shape in &figure.shapes {
        let id = group_id(shape);
        if current.as_ref().is_none_or(|(open, _)| *open != id) {
            if let Some((_, group)) = current.take() {
                document = document.add(group);
            }
            let group = Group::new()
                .set("id", id.clone())
                .set("class", shape.element.name());
            current = Some((id, group));
        }
        if let Some((_, group)) = current.as_mut() {
            group.append(shape_node(shape, namer.shape(shape).name()));
        }
    }
    if let Some((_, group)) = current {
        document = document.add(group);
    }
    if !figure.texts.is_empty() {
        let mut labels = Group::new()
            .set("id", "labels")
            .set("font-family", FONT_FAMILY);
        for text in &figure.texts {
            let mut node = text_node(text);
            if let Some(name) = namer.text(text.color).name() {
                node = node.set("class", format!("{} {name}", text.element.name()));
            }
            labels = labels.add(node);
        }
        document = document.add(labels);
    }
    document.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Element;

    fn lecture_svg() -> String {
        svg_document(
            &crate::projected::lecture_example(),
            &Provenance::for_tests("{\"a\": \"<&>\"}"),
            None,
        )
    }

    #[test]
    fn every_element_has_its_group_and_text_is_text() {
        let svg = lecture_svg();
        // The lecture's example shows every element but those drawn on request.
        let shown = Element::ALL
            .iter()
            .filter(|e| !crate::scene::ElementSet::ON_REQUEST.contains(e));
        for &e in shown {
            assert!(
                svg.contains(&format!("<g class=\"{0}\" id=\"{0}\"", e.name()))
                    || svg.contains(&format!("id=\"{}\"", e.name())),
                "{e}"
            );
        }
        assert!(svg.contains("id=\"axes-behind-sphere\""));
        assert!(svg.contains("<tspan font-style=\"italic\">Q</tspan>\n</text>"));
        assert!(svg.contains("<tspan font-style=\"italic\">θ</tspan> = 45°\n</text>"));
        assert!(svg.contains("<radialGradient"));
        assert!(svg.contains("stroke-dasharray"));
        assert!(
            svg.contains("class=\"eulerlab-theta\""),
            "colours are classes"
        );
        assert!(svg.contains(" eulerlab-ink\""), "labels too");
    }

    #[test]
    fn ids_are_unique() {
        let svg = lecture_svg();
        let ids: Vec<&str> = svg
            .split("id=\"")
            .skip(1)
            .map(|s| s.split('"').next().unwrap())
            .collect();
        let unique: std::collections::BTreeSet<&&str> = ids.iter().collect();
        assert_eq!(ids.len(), unique.len(), "{ids:?}");
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(1.0), "1");
        assert_eq!(number(1.256), "1.26");
        assert_eq!(number(-0.001), "0");
        assert_eq!(number(400.5), "400.5");
    }
}
