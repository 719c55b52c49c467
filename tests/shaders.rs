//! Every WGSL shader parses and validates with naga (no GPU needed) and has the entry points
//! the renderer names, both as files (with the shared prelude in front, as the renderer
//! loads them) and as the exact sources the renderer compiles.

use std::path::Path;

#[test]
fn the_renderers_sources_validate() {
    for source in [
        eulerlab::render::renderer::LINES_WGSL,
        eulerlab::render::renderer::MESH_WGSL,
        eulerlab::render::renderer::SPHERE_WGSL,
        eulerlab::render::blit::BLIT_WGSL,
        eulerlab::render::egui_painter::EGUI_WGSL,
    ] {
        let module = naga::front::wgsl::parse_str(source)
            .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    }
}

#[test]
fn every_shader_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let prelude = std::fs::read_to_string(dir.join("include/globals.wgsl")).expect("the prelude");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).expect("shaders/ exists") {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "wgsl") {
            continue;
        }
        let source = prelude.clone() + &std::fs::read_to_string(&path).unwrap();
        let module = naga::front::wgsl::parse_str(&source)
            .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&source)));
        let names: Vec<&str> = module
            .entry_points
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        assert!(
            names.contains(&"vs_main") && names.contains(&"fs_main"),
            "{}: {names:?}",
            path.display()
        );
        count += 1;
    }
    assert!(count >= 4, "shaders found: {count}");
}

#[test]
fn broken_shaders_are_caught() {
    let broken = "@vertex fn vs_main() -> @builtin(position) vec4<f32> { return 1.0; }";
    let module = naga::front::wgsl::parse_str(broken);
    let invalid = module.map(|m| {
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&m)
        .is_err()
    });
    assert!(invalid.unwrap_or(true));
}
