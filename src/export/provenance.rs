//! What a figure file says about itself (`Provenance`: the program, the parameters as
//! JSON and the figure in words), shared by the figure writer and the PNG, SVG, PDF and
//! TikZ back ends below it.

use super::png::{DESCRIPTION_KEY, PARAMS_KEY};
use crate::scene::describe::Description;

/// The program and version, as written into every figure.
pub fn software() -> String {
    format!("eulerlab {}", env!("CARGO_PKG_VERSION"))
}

/// What a figure file says about itself: the program, the parameters as JSON, and what it
/// shows in words (a lecture figure's; none for a window's screenshot or a worksheet's).
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    pub software: String,
    pub params: String,
    pub description: Option<Description>,
}

impl Provenance {
    /// A provenance for tests, with these parameters.
    #[cfg(test)]
    pub fn for_tests(params: &str) -> Provenance {
        Provenance {
            software: "eulerlab test".into(),
            params: params.into(),
            description: None,
        }
    }

    /// As PNG text chunks: tEXt for the program and the parameters, and the description
    /// (when there is one) under `Description`, which `encode_png` writes as UTF-8 iTXt.
    pub fn text_chunks(&self) -> Vec<(&'static str, String)> {
        let mut chunks = vec![
            ("Software", self.software.clone()),
            (PARAMS_KEY, self.params.clone()),
        ];
        if let Some(description) = &self.description {
            chunks.push((DESCRIPTION_KEY, description.text.clone()));
        }
        chunks
    }
}
