//! Placing a figure's texts (`place_texts`: captions, legend, labels, each label at the
//! cheapest of its candidate spots), as the window does whenever its view changes: the
//! lecture's example in a view of the window's size, and the gimbal figure with its legend.
//! The page runs the same code in WebAssembly, where its first frame spends this several
//! times over.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use eulerlab::input::figure_options::FigureOptions;
use eulerlab::projected::obstacles::Frame2d;
use eulerlab::projected::placement::place_texts;
use eulerlab::scene::{Params, build_raster_scene};

fn placements(c: &mut Criterion) {
    let (w, h) = (880.0, 760.0);
    let frame = Frame2d {
        origin: [0.0, 0.0],
        size: [w, h],
        units_per_point: 1.0,
    };
    let gimbal = FigureOptions {
        show: Some("sphere,axes,frame,gimbal,labels,legend".into()),
        ..Default::default()
    };
    let figures = [
        ("the lecture's example", Params::default()),
        (
            "the gimbal with its legend",
            gimbal.resolve().unwrap().params,
        ),
    ];
    let mut group = c.benchmark_group("place_texts");
    for (name, params) in figures {
        let scene = build_raster_scene(&params, w, h);
        group.bench_function(name, |b| b.iter(|| place_texts(black_box(&scene), frame)));
    }
    group.finish();
}

criterion_group!(benches, placements);
criterion_main!(benches);
